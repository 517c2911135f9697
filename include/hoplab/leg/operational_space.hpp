#pragma once
// Support-consistent operational space control of the CoG (paper sec. II.D-E, eq. 6-12):
//   Lambda* r_CoG'' + mu* + p* = F,  tau = J*^T F.
#include "hoplab/leg/params.hpp"

namespace hoplab {

struct OscTerms {
  Mat2 J_star;       // support reduced Jacobian (eq. 8)
  Mat2 Lambda_star;  // task inertia (eq. 9)
  Vec2 mu_star;      // projected Coriolis and centrifugal terms (eq. 10)
  Vec2 p_star;       // projected gravity (eq. 11)
};

// Throws InputError("q", ...) when the CoG task is singular at q (stretched or fully
// folded knee: the joints cannot move the CoG along the leg), for a non-finite q, a rate
// |qd| above kMaxLegSpeed, or g outside (0, kMaxLegGravity].
OscTerms osc_terms(const LegParams& p, const Vec4& q, const Vec4& qd, double g);

// SLIP control law (eq. 12): tau = J*^T (Lambda* (F_leg + m g_vec) / m + mu* + p*), the joint
// torques [tau_hip, tau_knee] that give the CoG of the supported leg the acceleration of a SLIP
// point mass pushed by the leg force F_leg (N, acting on the CoG; |F| within kMaxLegForce).
Vec2 slip_control_torque(const LegParams& p, const Vec4& q, const Vec4& qd, const Vec2& F_leg,
                         double g);

}  // namespace hoplab
