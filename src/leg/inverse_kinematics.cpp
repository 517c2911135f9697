#include "hoplab/leg/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "leg_terms.hpp"

namespace hoplab {

using namespace leg_detail;

namespace {

// Lengths of the CoG-to-foot chain d1 e(a1) + d2 e(a2).
struct CogFootChain {
  double d1, d2;
};
CogFootChain cog_foot_chain(const LegParams& p) {
  const CogArms arms = cog_arms(p);
  return {p.thigh.length - arms.k1, p.shank.length - arms.k2};
}

}  // namespace

LegLengthRange leg_length_range(const LegParams& p) {
  const CogFootChain c = cog_foot_chain(p);
  return {std::abs(c.d1 - c.d2), c.d1 + c.d2};
}

Vec2 joint_angles_at(const LegParams& p, double alpha, double l) {
  rules::angle_of_attack().check("alpha", alpha);
  const LegLengthRange range = leg_length_range(p);
  if (!(l >= range.l_min && l <= range.l_max))
    throw InputError("l",
                     "within [" + format_number(range.l_min) + ", " + format_number(range.l_max) +
                         "] (reachable CoG-to-foot distance)",
                     format_number(l));
  const CogFootChain c = cog_foot_chain(p);
  // Law of cosines; clamped against rounding at the ends of the range.
  const double cos_knee =
      std::clamp((l * l - c.d1 * c.d1 - c.d2 * c.d2) / (2 * c.d1 * c.d2), -1.0, 1.0);
  const double knee_flexion = std::acos(cos_knee);
  const double phi_knee = p.knee == Knee::forward ? -knee_flexion : knee_flexion;
  // Angle of the CoG-to-foot line from the thigh; the thigh is turned so that line is at alpha.
  const double line_from_thigh =
      std::atan2(c.d2 * std::sin(phi_knee), c.d1 + c.d2 * std::cos(phi_knee));
  return {alpha - line_from_thigh, phi_knee};
}

Posture posture_at_cog(const LegParams& p, double alpha, double l, const Vec2& cog) {
  Posture posture;
  posture.q << 0, 0, joint_angles_at(p, alpha, l);
  posture.q.head<2>() = cog - (cog_position(p, posture.q) - posture.q.head<2>());
  posture.inner_knee = inner_knee_angle(posture.q);
  return posture;
}

Posture posture_at_body(const LegParams& p, double alpha, double l, const Vec2& body) {
  Posture posture = posture_at_cog(p, alpha, l, Vec2::Zero());
  posture.q.head<2>() = body;
  return posture;
}

}  // namespace hoplab
