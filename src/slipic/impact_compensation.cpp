#include "hoplab/slipic/impact_compensation.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {

ImpactCompensation impact_compensation(const SlipicParams& params, double alpha, double k,
                                       const Vec2& v_minus, double dE) {
  require_finite("alpha", alpha);
  if (!(std::abs(alpha) < M_PI / 2))
    throw InputError("alpha", "in (-pi/2, pi/2)", format_number(alpha));
  require_positive("k", k);
  require_finite("dE", dE);
  const ImpactLoss impact = impact_loss(params.leg, alpha, params.l0, v_minus.x(), v_minus.y());
  if (!(dE >= -impact.dE))
    throw InputError("dE",
                     ">= -loss (-" + format_number(impact.dE) +
                         " J: the impact loss that the pre-compression returns)",
                     format_number(dE));
  // Eq. 16-17: the spring stores loss + dE at the touchdown length l0-.
  const double stored = impact.dE + dE;
  const LegSpring at_touchdown = make_spring(equivalent_slip(params), k);
  const double l0_plus = at_touchdown.rest_length_storing(params.l0, stored);
  // A commanded energy the leg cannot store: the rest length would lie beyond the stretched leg.
  const double reach = leg_length_range(params.leg).l_max;
  if (dE > 0 && !(l0_plus <= reach)) {
    const double most = at_touchdown.with_rest_length(reach).energy(params.l0) - impact.dE;
    throw InputError("dE",
                     "<= " + format_number(std::max(most, 0.0)) +
                         " J (l0+ = l0 + dl within the leg's reach " + format_number(reach) + " m)",
                     format_number(dE) + " (l0+ = " + format_number(l0_plus) + " m)");
  }
  if (params.spring == SpringKind::rectified && !(l0_plus < 2 * params.s_seg))
    throw InputError("l0+",
                     "< 2 s_seg = " + format_number(2 * params.s_seg) + " (a bent knee at rest)",
                     "none: loss + dE = " + format_number(stored) +
                         " J needs more than the knee flexion at l0-, " +
                         format_number(at_touchdown.knee_flexion(params.l0)) + " rad");
  return {impact.v_plus,       impact.dE, impact.fraction,
          l0_plus - params.l0, l0_plus,   at_touchdown.with_rest_length(l0_plus)};
}

}  // namespace hoplab
