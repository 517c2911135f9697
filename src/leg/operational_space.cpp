#include "hoplab/leg/operational_space.hpp"

#include <Eigen/LU>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/kinematics.hpp"

namespace hoplab {

namespace {

void check_state(const Vec4& q, const Vec4& qd, double g) {
  static const char* const q_names[] = {"q[1]", "q[2]", "q[3]", "q[4]"};
  static const char* const qd_names[] = {"qd[1]", "qd[2]", "qd[3]", "qd[4]"};
  for (int i = 0; i < 4; ++i) {
    require_finite(q_names[i], q[i]);
    if (!(std::abs(qd[i]) <= kMaxLegSpeed))
      throw InputError(qd_names[i], "within +-1000 (m/s, rad/s)", format_number(qd[i]));
  }
  rules::gravity().check("g", g);
}

}  // namespace

OscTerms osc_terms(const LegParams& p, const Vec4& q, const Vec4& qd, double g) {
  check_state(q, qd, g);
  const SupportTerms s = support_terms(p, q);
  const Mat24 J_cog = cog_jacobian(p, q);
  const Mat24 SN = selection_matrix() * s.N_s;
  // CoG acceleration per joint torque under the support constraint: J_CoG M^-1 (S N_s)^T.
  const Mat2 torque_to_cog = J_cog * s.M_inv * SN.transpose();
  const double det = torque_to_cog.determinant();
  if (!(std::abs(det) > 1e-10 * torque_to_cog.squaredNorm()))
    throw InputError("q",
                     "a posture where the joints move the CoG (knee neither stretched nor folded)",
                     "phi_knee = " + format_number(q[3]));
  OscTerms t;
  // Eq. 8.
  t.J_star = torque_to_cog * (SN * s.M_inv * SN.transpose()).inverse();
  // Eq. 9, read as (J_CoG M^-1 (S N_s)^T J*^T)^-1 (the printed J M^-1 S N_s J* does not
  // conform); with eq. 8 this makes J*^T Lambda* the inverse of torque_to_cog.
  t.Lambda_star = (torque_to_cog * t.J_star.transpose()).inverse();
  const Eigen::Matrix<double, 2, 4> projected = t.Lambda_star * J_cog * s.M_inv * s.N_s.transpose();
  // Eq. 10.
  t.mu_star = projected * coriolis_centrifugal(p, q, qd) -
              t.Lambda_star * cog_jacobian_dot_qd(p, q, qd) +
              t.Lambda_star * J_cog * s.M_inv * s.J_s.transpose() * s.Lambda_s *
                  support_jacobian_dot_qd(p, q, qd);
  // Eq. 11.
  t.p_star = projected * gravity_vector(p, q, g);
  return t;
}

Vec2 slip_control_torque(const LegParams& p, const Vec4& q, const Vec4& qd, const Vec2& F_leg,
                         double g) {
  for (int i = 0; i < 2; ++i)
    if (!(std::abs(F_leg[i]) <= kMaxLegForce))
      throw InputError(i == 0 ? "F[1]" : "F[2]", "within +-1e7 N", format_number(F_leg[i]));
  const OscTerms t = osc_terms(p, q, qd, g);
  const double m = p.total_mass();
  const Vec2 cog_acceleration = (F_leg + m * Vec2(0, -g)) / m;  // eq. 1
  return t.J_star.transpose() * (t.Lambda_star * cog_acceleration + t.mu_star + t.p_star);
}

}  // namespace hoplab
