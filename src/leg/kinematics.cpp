#include "hoplab/leg/kinematics.hpp"

#include <cmath>

#include "leg_terms.hpp"

namespace hoplab {

using namespace leg_detail;

Vec2 knee_position(const LegParams& p, const Vec4& q) {
  const SegmentAngles a = segment_angles(q);
  return q.head<2>() + p.thigh.length * direction(a.s1, a.c1);
}

Vec2 cog_position(const LegParams& p, const Vec4& q) {
  const SegmentAngles a = segment_angles(q);
  const CogArms arms = cog_arms(p);
  return q.head<2>() + arms.k1 * direction(a.s1, a.c1) + arms.k2 * direction(a.s2, a.c2);
}

Mat24 cog_jacobian(const LegParams& p, const Vec4& q) {
  const CogArms arms = cog_arms(p);
  return chain_jacobian(arms.k1, arms.k2, segment_angles(q));
}

CogMotion cog_motion(const LegParams& p, const Vec4& q, const Vec4& qd) {
  const SegmentAngles a = segment_angles(q);
  const CogArms arms = cog_arms(p);
  const Vec2 position =
      q.head<2>() + arms.k1 * direction(a.s1, a.c1) + arms.k2 * direction(a.s2, a.c2);
  const Mat24 jacobian = chain_jacobian(arms.k1, arms.k2, a);
  return {position, jacobian * qd};
}

Vec2 cog_jacobian_dot_qd(const LegParams& p, const Vec4& q, const Vec4& qd) {
  const CogArms arms = cog_arms(p);
  return chain_jacobian_dot_qd(arms.k1, arms.k2, segment_angles(q), qd);
}

Vec2 foot_position(const LegParams& p, const Vec4& q) {
  const SegmentAngles a = segment_angles(q);
  return q.head<2>() + p.thigh.length * direction(a.s1, a.c1) +
         p.shank.length * direction(a.s2, a.c2);
}

Mat24 support_jacobian(const LegParams& p, const Vec4& q) {
  return chain_jacobian(p.thigh.length, p.shank.length, segment_angles(q));
}

Vec2 support_jacobian_dot_qd(const LegParams& p, const Vec4& q, const Vec4& qd) {
  return chain_jacobian_dot_qd(p.thigh.length, p.shank.length, segment_angles(q), qd);
}

double inner_knee_angle(const Vec4& q) {
  return M_PI - std::abs(q[3]);
}

}  // namespace hoplab
