#include "hoplab/sim/sim_params.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {
namespace {

// value finite and in [lo, hi]; the rule names the range and its unit.
void require_in(const char* name, double value, double lo, double hi, const char* range) {
  require_finite(name, value);
  if (!(value >= lo && value <= hi)) throw InputError(name, range, format_number(value));
}

// The bodies ODE can step: masses and inertias that keep its mass matrices well away from
// overflow, segments no longer than a building.
void require_simulable(const char* name, const Segment& s) {
  const std::string at(name);
  require_in((at + ".mass").c_str(), s.mass, 0, 1e4, "in [0, 1e4] kg (the ODE leg)");
  require_in((at + ".inertia").c_str(), s.inertia, 0, 1e4, "in [0, 1e4] kg m^2 (the ODE leg)");
  require_in((at + ".length").c_str(), s.length, 0, 10, "in (0, 10] m (the ODE leg)");
}

}  // namespace

void validate(const LegSimParams& p) {
  // The leg, k, l0 within reach, g and the spring law: those of its SLIPic model.
  validate(equivalent_slipic(p));
  require_in("body_mass", p.leg.body_mass, 0, 1e4, "in (0, 1e4] kg (the ODE leg)");
  require_simulable("thigh", p.leg.thigh);
  require_simulable("shank", p.leg.shank);
  require_in("g", p.g, 0, 1000, "in (0, 1000] m/s^2 (the ODE leg)");
  require_in("dt", p.dt, 1e-6, 1e-2, "in [1e-6, 0.01] s");
  require_nonnegative("mu", p.mu);
  require_positive("foot_radius", p.foot_radius);
  if (!(p.foot_radius <= 0.05))
    throw InputError("foot_radius", "<= 0.05", format_number(p.foot_radius));
  require_positive("flight_bandwidth", p.flight_bandwidth);
  require_in("flight_bandwidth", p.flight_bandwidth, 0, 1e5, "in (0, 1e5] rad/s");
  require_in("trace_dt", p.trace_dt, 0, 1, "in [0, 1] s (0: a row every step)");
  require_positive("flight_horizon", p.flight_horizon);
  require_in("flight_horizon", p.flight_horizon, 0, 1000, "in (0, 1000] s");
  if (p.max_torque) require_positive("max_torque", *p.max_torque);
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
  if (p.max_torque) j["max_torque"] = *p.max_torque;
  return j;
}

}  // namespace hoplab
