#pragma once
// Shared closed-form building blocks of the leg (private to src/leg): segment directions and the
// CoG arms of kinematics.hpp.
#include <cmath>

#include "hoplab/leg/params.hpp"

namespace hoplab::leg_detail {

// Absolute segment angles a1 = phi_hip, a2 = phi_hip + phi_knee, as sines and cosines.
struct SegmentAngles {
  double s1, c1, s2, c2;
};
inline SegmentAngles segment_angles(const Vec4& q) {
  return {std::sin(q[2]), std::cos(q[2]), std::sin(q[2] + q[3]), std::cos(q[2] + q[3])};
}
// Segment direction e(a) = (sin a, -cos a) (down the segment) and its derivative n(a) = de/da.
inline Vec2 direction(double s, double c) {
  return {s, -c};
}
inline Vec2 direction_rate(double s, double c) {
  return {c, s};
}

// CoG = hip + k1 e(a1) + k2 e(a2).
struct CogArms {
  double m;   // total mass
  double k1;  // (m1 c1 + m2 L1) / m
  double k2;  // m2 c2 / m
};
inline CogArms cog_arms(const LegParams& p) {
  const double m = p.total_mass();
  return {m, (p.thigh.mass * p.thigh.com + p.shank.mass * p.thigh.length) / m,
          p.shank.mass * p.shank.com / m};
}

// Columns 3 and 4 of a Jacobian of hip + r1 e(a1) + r2 e(a2); columns 1-2 are the identity.
inline Mat24 chain_jacobian(double r1, double r2, const SegmentAngles& a) {
  Mat24 J;
  J.leftCols<2>().setIdentity();
  J.col(3) = r2 * direction_rate(a.s2, a.c2);
  J.col(2) = r1 * direction_rate(a.s1, a.c1) + J.col(3);
  return J;
}
// dJ/dt qd of the same chain: -(r1 e(a1) w1^2 + r2 e(a2) w2^2), w1 = a1', w2 = a2'.
inline Vec2 chain_jacobian_dot_qd(double r1, double r2, const SegmentAngles& a, const Vec4& qd) {
  const double w1 = qd[2], w2 = qd[2] + qd[3];
  return -(r1 * w1 * w1 * direction(a.s1, a.c1) + r2 * w2 * w2 * direction(a.s2, a.c2));
}

}  // namespace hoplab::leg_detail
