#include "hoplab/leg/impact.hpp"

#include <cmath>
#include <utility>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"

namespace hoplab {

Vec4 impact_velocity(const LegParams& p, const Vec4& q, const Vec4& qd_minus) {
  return support_terms(p, q).N_s * qd_minus;  // eq. 5
}

Mat2 cog_impact_map(const LegParams& p, double alpha, double l) {
  const Vec4 q = posture_at_cog(p, alpha, l, Vec2::Zero()).q;
  // Eq. 15; J_CoG^# = [I; 0], so N_s J_CoG^# is the first two columns of N_s.
  return cog_jacobian(p, q) * support_terms(p, q).N_s.leftCols<2>();
}

ImpactLoss impact_loss(const LegParams& p, double alpha, double l, double vx, double vy) {
  for (auto [name, v] : {std::pair<const char*, double>{"vx", vx}, {"vy", vy}})
    if (!(std::abs(v) <= kMaxLegSpeed))
      throw InputError(name, "a speed within +-1000 m/s", format_number(v));
  ImpactLoss result;
  result.q = posture_at_cog(p, alpha, l, Vec2::Zero()).q;
  const Vec2 v_minus(vx, vy);
  Vec4 qd_minus;
  qd_minus << v_minus, 0, 0;
  const SupportTerms s = support_terms(p, result.q);
  result.impulse = -s.Lambda_s * (s.J_s * qd_minus);
  result.qd_plus = s.N_s * qd_minus;  // eq. 5
  result.v_plus = cog_jacobian(p, result.q) * result.qd_plus;
  const double m = p.total_mass();
  const double kinetic_before = 0.5 * m * v_minus.squaredNorm();
  result.dE = kinetic_before - 0.5 * m * result.v_plus.squaredNorm();  // eq. 17
  result.fraction = kinetic_before > 0 ? result.dE / kinetic_before : 0.0;
  result.dissipated =
      kinetic_energy(p, result.q, qd_minus) - kinetic_energy(p, result.q, result.qd_plus);
  return result;
}

}  // namespace hoplab
