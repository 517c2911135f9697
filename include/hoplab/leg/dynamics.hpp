#pragma once
// Rigid-body dynamics of the planar leg in closed form (paper eq. 2-4):
//   M qdd + b + g + J_s^T F_s = S^T tau,   S = [0 0 1 0; 0 0 0 1].
// F_s is the force the foot exerts on the ground; the ground reaction on the foot is -F_s.
// g is the gravitational acceleration (m/s^2, gravity vector (0, -g)).
#include "hoplab/leg/params.hpp"

namespace hoplab {

// Actuator selection matrix S of eq. 2.
Mat24 selection_matrix();

Mat4 mass_matrix(const LegParams& p, const Vec4& q);
// Coriolis and centrifugal vector b(q, qd).
Vec4 coriolis_centrifugal(const LegParams& p, const Vec4& q, const Vec4& qd);
// Christoffel-symbol Coriolis matrix C(q, qd): b = C qd, dM/dt - 2 C skew-symmetric.
Mat4 coriolis_matrix(const LegParams& p, const Vec4& q, const Vec4& qd);
// Gravity vector g(q) = dV/dq, V = m g y_CoG.
Vec4 gravity_vector(const LegParams& p, const Vec4& q, double g);

double kinetic_energy(const LegParams& p, const Vec4& q, const Vec4& qd);
// m g y_CoG (zero at y = 0).
double potential_energy(const LegParams& p, const Vec4& q, double g);

// Support-space inertia Lambda_s = (J_s M^-1 J_s^T)^-1 and the dynamically consistent support
// null-space N_s = I - M^-1 J_s^T Lambda_s J_s (eq. 4), with M^-1 for reuse.
struct SupportTerms {
  Mat4 M_inv;
  Mat24 J_s;
  Mat2 Lambda_s;
  Mat4 N_s;
};
SupportTerms support_terms(const LegParams& p, const Vec4& q);

// Stance: eq. 2 with the contact condition of eq. 3 (foot acceleration zero).
struct StanceAcceleration {
  Vec4 qdd;
  Vec2 ground_reaction;  // force of the ground on the foot, -F_s (N)
};
StanceAcceleration stance_dynamics(const LegParams& p, const Vec4& q, const Vec4& qd,
                                   const Vec2& tau, double g);
// Flight: eq. 2 with F_s = 0.
Vec4 flight_dynamics(const LegParams& p, const Vec4& q, const Vec4& qd, const Vec2& tau, double g);

}  // namespace hoplab
