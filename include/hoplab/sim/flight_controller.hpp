#pragma once
// Flight controller of the simulated leg: computed-torque tracking of the joint angles of the
// touchdown posture (inverse kinematics for the next alpha and l0-, paper sec. II.E). The joint
// error obeys e'' + 2 w e' + w^2 e = 0 (critically damped, bandwidth w), so the posture is
// reached with zero joint velocity; the joint torques are internal, so the CoG stays ballistic.
#include "hoplab/leg/params.hpp"
#include "hoplab/sim/leg_world.hpp"

namespace hoplab {

class FlightController {
 public:
  FlightController(const LegParams& leg, double g, double bandwidth);

  void set_target(const Vec2& joints) { target_ = joints; }  // [phi_hip, phi_knee] (rad)
  // tau = (S M^-1 S^T)^-1 (theta''_des + S M^-1 (b + g)) from M qdd + b + g = S^T tau (eq. 2).
  Vec2 torque(const LegState& s) const;

 private:
  const LegParams& leg_;
  double g_, bandwidth_;
  Vec2 target_ = Vec2::Zero();
};

}  // namespace hoplab
