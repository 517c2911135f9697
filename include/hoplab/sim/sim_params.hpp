#pragma once
// Parameters of the articulated leg simulated in ODE under the SLIPic operational space
// controller (paper sec. II.D-G, III.A). Plain struct; validate() throws
// InputError(parameter, ...).
#include <nlohmann/json.hpp>

#include "hoplab/core/units.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/slip/spring_law.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

// One joint's actuator as a DC motor behind its gearbox: stall torque and no-load speed. A
// torque that drives the joint (tau omega > 0) is available up to torque (1 - |omega| / speed),
// the motor's linear torque-speed line; a braking torque up to `torque`. Infinite: no limit.
struct JointActuator {
  double torque = 150;  // N m
  double speed = 60;    // rad/s
};

enum class OnSaturation { flag, fail };

// The actuators' limits. Defaults (the paper publishes no actuator data): 150 N m is about twice
// the largest knee torque of the paper's Fig. 5 (72 N m); 60 rad/s is about 1.25x the fastest
// joint of the default leg's Fig. 2 stance (48 rad/s, the knee). Both are assumptions of hoplab,
// sized so the paper's stances run unsaturated while the straight knee's demand (thousands of
// N m) saturates; the flight's tracking may saturate for a few steps after lift-off.
struct ActuatorLimits {
  JointActuator hip, knee;
  OnSaturation on_saturation = OnSaturation::flag;
};

struct LegSimParams {
  LegParams leg;
  double l0 = 0.30;  // m, touchdown length l0- (CoG to foot)
  double g = kStandardGravity;
  // The virtual SLIP spring: linear k (eq. 1), or kinematically rectified (eq. 13-14) with
  // segment length s_seg and knee stiffness c_rot (unset: stiffness at rest equal to k at l0).
  SpringLaw spring;
  double dt = 1e-4;           // s, ODE step, in (0, 1e-2]
  double mu = 1.0;            // Coulomb friction coefficient of the foot-ground contact
  double foot_radius = 1e-3;  // m, radius of the foot sphere (its centre is the foot point)
  // Flight joint tracking: natural frequency of the critically damped joint error (rad/s).
  double flight_bandwidth = 40;
  // m: the swing foot retracts (knee flexion) to pass this far above the highest ground
  // between its lift-off and the next touchdown, then extends to the touchdown posture.
  double clearance = 0.02;
  // m: the stance rest length l0+ stays at least this far below the stretched leg's reach.
  double reach_margin = 0.005;
  double trace_dt = 1e-3;  // s between trace rows (0: every step); phase changes always get a row
  double flight_horizon = 10;  // s, longest flight before failure no_touchdown
  ActuatorLimits actuators;
};

// l0, g, dt, mu, foot_radius, flight_bandwidth, trace_dt, flight_horizon, clearance,
// reach_margin, the actuators' hip/knee_torque_limit, hip/knee_speed_limit and on_saturation,
// then the spring law's (the leg is a hop.Leg, read as one value).
template <>
const ParameterTable<LegSimParams>& parameter_table<LegSimParams>();

// The table's rules, then those that join fields: the leg simulable by ODE, l0 within reach,
// trace_dt >= dt, motors that hold the robot standing, a spring that holds its weight.
void validate(const LegSimParams& params);
// The SLIPic model whose CoG motion the controller imposes (same leg, spring, l0, g and foot
// radius; an edge contact fails).
SlipicParams equivalent_slipic(const LegSimParams& params);
nlohmann::json to_json(const LegSimParams& params);

}  // namespace hoplab
