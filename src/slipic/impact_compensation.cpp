#include "hoplab/slipic/impact_compensation.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {

Precompression precompress(const SpringLaw& law, double l0, double k, double loss, double dE) {
  Precompression out;
  out.stored = loss + dE;
  if (!(out.stored >= 0))
    throw InputError("dE",
                     ">= -loss (" + format_number(-loss) +
                         " J: the impact loss that the pre-compression returns)",
                     format_number(dE));
  const LegSpring at_touchdown = stance_spring(law, l0, k);
  out.l0_plus = at_touchdown.rest_length_storing(l0, out.stored);  // eq. 16 (eq. 13 rectified)
  out.dl = out.l0_plus - l0;
  out.spring =
      std::isfinite(out.l0_plus) ? at_touchdown.with_rest_length(out.l0_plus) : at_touchdown;
  return out;
}

ImpactCompensation impact_compensation(const SlipicParams& params, double alpha, double k,
                                       const Vec2& v_minus, double dE) {
  rules::angle_of_attack().check("alpha", alpha);
  require_positive("k", k);
  require_finite("dE", dE);
  const ImpactLoss impact = impact_loss(params.leg, alpha, params.l0, v_minus.x(), v_minus.y());
  // Eq. 16-17: the spring stores loss + dE at the touchdown length l0-.
  const Precompression pc = precompress(params.spring, params.l0, k, impact.dE, dE);
  // A commanded energy the leg cannot store: the rest length would come closer to the stretched
  // leg than the reach margin (the singular straight knee).
  const double reach = leg_length_range(params.leg).l_max - params.reach_margin;
  if (dE > 0 && !(pc.l0_plus <= reach)) {
    const LegSpring at_reach = stance_spring(params.spring, params.l0, k).with_rest_length(reach);
    const double most = at_reach.energy(params.l0) - impact.dE;
    throw InputError("dE",
                     "<= " + format_number(std::max(most, 0.0)) +
                         " J (l0+ = l0 + dl within the leg's reach less reach_margin, " +
                         format_number(reach) + " m)",
                     format_number(dE) + " (l0+ = " + format_number(pc.l0_plus) + " m)");
  }
  if (params.spring.kind == SpringKind::rectified && !(pc.l0_plus < 2 * params.spring.s_seg))
    throw InputError(
        "l0+", "< 2 s_seg = " + format_number(2 * params.spring.s_seg) + " (a bent knee at rest)",
        "none: loss + dE = " + format_number(pc.stored) +
            " J needs more than the knee flexion at l0-, " +
            format_number(pc.spring.knee_flexion(params.l0)) + " rad");
  return {impact.v_plus, impact.dE, impact.fraction, pc.dl, pc.l0_plus, pc.spring};
}

}  // namespace hoplab
