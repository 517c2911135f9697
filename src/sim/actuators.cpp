#include "hoplab/sim/actuators.hpp"

#include <algorithm>
#include <cmath>

namespace hoplab {

double available_torque(const JointActuator& joint, double demand, double rate) {
  if (demand * rate <= 0) return joint.torque;  // braking, or at rest
  if (std::isinf(joint.speed)) return joint.torque;
  return joint.torque * std::max(0.0, 1 - std::abs(rate) / joint.speed);
}

ActuatedTorque actuate(const ActuatorLimits& limits, const Vec2& demand, const Vec2& rates) {
  ActuatedTorque out;
  const JointActuator* joints[2] = {&limits.hip, &limits.knee};
  for (int j = 0; j < 2; ++j) {
    const double most = available_torque(*joints[j], demand[j], rates[j]);
    out.applied[j] = std::clamp(demand[j], -most, most);
    out.saturated = out.saturated || std::abs(demand[j]) > most;
  }
  return out;
}

}  // namespace hoplab
