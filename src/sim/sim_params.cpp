#include "hoplab/sim/sim_params.hpp"

#include <cmath>
#include <cstdio>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/operational_space.hpp"

namespace hoplab {
namespace {

// A bound computed from the parameters, to 6 significant digits (176.58, not 176.57999999999998).
std::string rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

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

// A limit no leg can run with: a joint that cannot hold the robot's weight standing on its foot
// at the touchdown length l0 (the stance torque of eq. 12 at rest, F = m g up).
void require_standing_torque(const LegSimParams& p) {
  const Posture stand = posture_at_cog(p.leg, 0, p.l0, Vec2::Zero());
  const Vec2 weight(0, p.leg.total_mass() * p.g);
  const Vec2 tau = slip_control_torque(p.leg, stand.q, Vec4::Zero(), weight, p.g).cwiseAbs();
  const JointActuator* joints[2] = {&p.actuators.hip, &p.actuators.knee};
  const char* names[2] = {"hip_torque_limit", "knee_torque_limit"};
  for (int j = 0; j < 2; ++j)
    if (!(joints[j]->torque >= tau[j]))
      throw InputError(names[j],
                       ">= " + rounded(tau[j]) +
                           " N m (the torque that holds the robot's weight standing at l0)",
                       format_number(joints[j]->torque));
}

ParameterTable<ActuatorLimits> actuator_table() {
  using A = ActuatorLimits;
  auto torque = [](const char* which) {
    return number_field("torque", &JointActuator::torque, "N m", Rule::limit(),
                        std::string(which) + " motor's stall torque");
  };
  auto speed = [](const char* which) {
    return number_field(
        "speed", &JointActuator::speed, "rad/s", Rule::limit(),
        std::string(which) + " motor's no-load speed (driving torque falls linearly to 0 at it)");
  };
  return {
      renamed(nested_field(&A::hip, torque("hip")), "hip_torque_limit"),
      renamed(nested_field(&A::knee, torque("knee")), "knee_torque_limit"),
      renamed(nested_field(&A::hip, speed("hip")), "hip_speed_limit"),
      renamed(nested_field(&A::knee, speed("knee")), "knee_speed_limit"),
      choice_field("on_saturation", &A::on_saturation, {"flag", "fail"},
                   "a demand beyond its motor: clipped and counted (flag) or failure "
                   "torque_saturated (fail)"),
  };
}

}  // namespace

template <>
const ParameterTable<LegSimParams>& parameter_table<LegSimParams>() {
  using P = LegSimParams;
  static const ParameterTable<P> table = [] {
    ParameterTable<P> t = {
        number_field("l0", &P::l0, "m", rules::length(), "touchdown length l0- (CoG to foot)"),
        number_field("g", &P::g, "m/s^2", rules::gravity(), "gravity"),
        number_field("dt", &P::dt, "s", Rule::closed(1e-6, 0.01), "ODE time step"),
        number_field("mu", &P::mu, "", Rule::nonnegative(),
                     "Coulomb friction coefficient of the foot on the ground (the foot sticks "
                     "while |F_t| < mu F_n and slides beyond)"),
        number_field("foot_radius", &P::foot_radius, "m", Rule::open_closed(0, 0.05),
                     "radius of the foot sphere"),
        number_field("flight_bandwidth", &P::flight_bandwidth, "rad/s", Rule::open_closed(0, 1e5),
                     "natural frequency of the flight joint tracking (critically damped)"),
        number_field("trace_dt", &P::trace_dt, "s", Rule::closed(0, 1),
                     "time between trace rows (0: every ODE step)"),
        number_field("flight_horizon", &P::flight_horizon, "s", Rule::open_closed(0, 1000),
                     "longest flight before failure no_touchdown"),
        number_field("clearance", &P::clearance, "m", Rule::closed(0, 1),
                     "the swing foot retracts to pass this far above the highest ground before "
                     "the next touchdown"),
        number_field("reach_margin", &P::reach_margin, "m", Rule::nonnegative(),
                     "the stance rest length l0+ stays this far below the stretched leg's reach "
                     "(beyond: failure beyond_reach)"),
    };
    append_fields(t, &P::actuators, actuator_table());
    append_fields(t, &P::spring, parameter_table<SpringLaw>());
    return t;
  }();
  return table;
}

void validate(const LegSimParams& p) {
  // The leg, k, l0 within reach, g and the spring law: those of its SLIPic model.
  validate(equivalent_slipic(p));
  require_in("body_mass", p.leg.body_mass, 0, 1e4, "in (0, 1e4] kg (the ODE leg)");
  require_simulable("thigh", p.leg.thigh);
  require_simulable("shank", p.leg.shank);
  check_fields(parameter_table<LegSimParams>(), p);
  const double reach = leg_length_range(p.leg).l_max;
  if (!(p.reach_margin < reach - p.l0))
    throw InputError("reach_margin",
                     "< " + format_number(reach - p.l0) + " m (the leg's reach " +
                         format_number(reach) + " m less l0)",
                     format_number(p.reach_margin));
  if (p.trace_dt > 0 && p.trace_dt < p.dt)
    throw InputError("trace_dt", "0 (a row every step) or >= dt = " + format_number(p.dt) + " s",
                     format_number(p.trace_dt));
  require_standing_torque(p);
  // A spring too soft to hold the robot's weight within l0 has no stance to simulate (and a
  // stance period beyond any horizon).
  const double k = stiffness_at_rest(p.spring, p.l0), holding = p.leg.total_mass() * p.g / p.l0;
  if (!(k >= holding))
    throw InputError("k",
                     ">= m g / l0 = " + rounded(holding) +
                         " N/m (a spring that holds the robot's weight within l0)",
                     format_number(k));
}

SlipicParams equivalent_slipic(const LegSimParams& p) {
  SlipicParams slipic{p.leg, p.l0, p.g, p.spring, {}, {p.foot_radius, false}};
  slipic.reach_margin = p.reach_margin;
  return slipic;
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
                      {"clearance", p.clearance},
                      {"reach_margin", p.reach_margin},
                      {"trace_dt", p.trace_dt},
                      {"flight_horizon", p.flight_horizon},
                      {"integrator", "ODE dWorldStep"}};
  add_to_json(p.spring, p.l0, j);
  // JSON has no infinity: an unlimited actuator is null.
  auto limit = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  j["actuators"] = {
      {"hip", {{"torque", limit(p.actuators.hip.torque)}, {"speed", limit(p.actuators.hip.speed)}}},
      {"knee",
       {{"torque", limit(p.actuators.knee.torque)}, {"speed", limit(p.actuators.knee.speed)}}},
      {"on_saturation", p.actuators.on_saturation == OnSaturation::fail ? "fail" : "flag"}};
  return j;
}

}  // namespace hoplab
