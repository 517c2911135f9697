#pragma once
// Closed-form kinematics of the planar leg (conventions in params.hpp). With the segment
// directions e(a) = (sin a, -cos a), a1 = phi_hip, a2 = phi_hip + phi_knee:
//   knee = hip + L1 e(a1), foot = knee + L2 e(a2),
//   CoG  = hip + k1 e(a1) + k2 e(a2),  k1 = (m1 c1 + m2 L1) / m,  k2 = m2 c2 / m.
#include "hoplab/leg/params.hpp"

namespace hoplab {

Vec2 knee_position(const LegParams& p, const Vec4& q);

// Aggregated centre of gravity r_CoG of body, thigh and shank.
Vec2 cog_position(const LegParams& p, const Vec4& q);
// J_CoG = d r_CoG / dq (2x4) and dJ_CoG/dt * qd.
Mat24 cog_jacobian(const LegParams& p, const Vec4& q);
Vec2 cog_jacobian_dot_qd(const LegParams& p, const Vec4& q, const Vec4& qd);
// The CoG's position and velocity: cog_position(p, q) and cog_jacobian(p, q) * qd, the same
// values from one evaluation of the segment angles (the simulation observes both every step).
struct CogMotion {
  Vec2 position, velocity;
};
CogMotion cog_motion(const LegParams& p, const Vec4& q, const Vec4& qd);

// Foot point x_s, support Jacobian J_s = d x_s / dq (2x4) and dJ_s/dt * qd (eq. 3).
Vec2 foot_position(const LegParams& p, const Vec4& q);
Mat24 support_jacobian(const LegParams& p, const Vec4& q);
Vec2 support_jacobian_dot_qd(const LegParams& p, const Vec4& q, const Vec4& qd);

// The paper's inner knee angle: pi - |phi_knee| (pi = stretched).
double inner_knee_angle(const Vec4& q);

}  // namespace hoplab
