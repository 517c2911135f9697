#include "hoplab/sim/sim_params.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {
void validate(const LegSimParams& p) {
  // The leg, k, l0 within reach, g and the spring law: those of its SLIPic model.
  validate(equivalent_slipic(p));
  require_finite("dt", p.dt);
  if (!(p.dt > 0 && p.dt <= 1e-2)) throw InputError("dt", "in (0, 0.01]", format_number(p.dt));
  require_nonnegative("mu", p.mu);
  require_positive("foot_radius", p.foot_radius);
  if (!(p.foot_radius <= 0.05))
    throw InputError("foot_radius", "<= 0.05", format_number(p.foot_radius));
  require_positive("flight_bandwidth", p.flight_bandwidth);
  require_nonnegative("trace_dt", p.trace_dt);
  require_positive("flight_horizon", p.flight_horizon);
}

SlipicParams equivalent_slipic(const LegSimParams& p) {
  return {p.leg, p.l0, p.g, p.spring, {}, {p.foot_radius, false}};
}

nlohmann::json to_json(const LegSimParams& p) {
  nlohmann::json j = {{"model", "legsim"},
                      {"leg", to_json(p.leg)},
                      {"l0", p.l0},
                      {"g", p.g},
                      {"dt", p.dt},
                      {"mu", p.mu},
                      {"foot_radius", p.foot_radius},
                      {"flight_bandwidth", p.flight_bandwidth},
                      {"trace_dt", p.trace_dt},
                      {"flight_horizon", p.flight_horizon},
                      {"integrator", "ODE dWorldStep"}};
  add_to_json(p.spring, p.l0, j);
  return j;
}

}  // namespace hoplab
