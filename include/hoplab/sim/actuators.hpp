#pragma once
// The joints' actuators (sim_params.hpp, ActuatorLimits): each a DC motor behind its gearbox
// with a stall torque and a no-load speed. A torque that drives the joint (tau omega > 0) is
// available up to torque (1 - |omega| / speed), the motor's linear torque-speed line, none at
// or beyond the no-load speed; a braking torque up to the stall torque at any speed.
#include "hoplab/leg/params.hpp"
#include "hoplab/sim/sim_params.hpp"

namespace hoplab {

struct ActuatedTorque {
  Vec2 applied = Vec2::Zero();  // [tau_hip, tau_knee] (N m) the motors give
  bool saturated = false;       // a demand exceeded what its motor could give
};

// The largest torque of sign `demand` that `joint` gives at joint rate `rate` (rad/s).
double available_torque(const JointActuator& joint, double demand, double rate);
// The demand [tau_hip, tau_knee] clipped joint by joint to what the motors give at the joint
// rates [phi_hip', phi_knee'].
ActuatedTorque actuate(const ActuatorLimits& limits, const Vec2& demand, const Vec2& rates);

}  // namespace hoplab
