#pragma once
// Touchdown collision of the leg (paper eq. 5, 15, 17): the foot is stopped by a plastic impulse.
// The impulse is whatever stops the foot; a caller that needs a physical touchdown checks that
// it pushes (impulse.y() > 0) and, if it cares, that it lies in the friction cone.
#include "hoplab/leg/params.hpp"

namespace hoplab {

// Eq. 5: qd+ = N_s qd- (the foot velocity after the impact is zero).
Vec4 impact_velocity(const LegParams& p, const Vec4& q, const Vec4& qd_minus);

// Eq. 15: C(alpha, l) = J_CoG N_s J_CoG^#, the map of the CoG velocity across the impact at the
// touchdown posture for (alpha, l) (inverse_kinematics.hpp) with zero joint velocity before the
// impact, J_CoG^# v = [v; 0; 0].
Mat2 cog_impact_map(const LegParams& p, double alpha, double l);

struct ImpactLoss {
  double dE;        // eq. 17: 0.5 m (|v-|^2 - |v+|^2), loss of CoG kinetic energy (J), >= 0
  double fraction;  // dE / (0.5 m |v-|^2); 0 when v- = 0
  Vec2 v_plus;      // CoG velocity after the impact (m/s)
  Vec4 q;           // touchdown posture (CoG at the origin)
  Vec4 qd_plus;     // joint-space velocity after the impact
  Vec2 impulse;     // impulse of the ground on the foot, -Lambda_s J_s qd- (N s)
  // Mechanical energy dissipated in the collision, 0.5 (qd-^T M qd- - qd+^T M qd+) (J), in
  // [0, dE]: the rest of dE stays as kinetic energy of the segments relative to the CoG.
  double dissipated;
};
// InputError for a speed |vx| or |vy| above kMaxLegSpeed, or a posture out of range.
ImpactLoss impact_loss(const LegParams& p, double alpha, double l, double vx, double vy);

}  // namespace hoplab
