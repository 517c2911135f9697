#pragma once
// Flight controller of the simulated leg: computed-torque tracking of the swing
// (swing_trajectory.hpp, paper sec. II.E for the touchdown posture). The swing's joint reference
// theta_r(t) comes from inverse kinematics of its polar reference, its rates and accelerations
// by central differences; the joint error obeys e'' + 2 w e' + w^2 e = 0 (critically damped,
// bandwidth w) about it. The joint torques are internal, so the CoG stays ballistic.
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/sim/leg_world.hpp"
#include "hoplab/sim/swing_trajectory.hpp"

namespace hoplab {

class FlightController {
 public:
  FlightController(const LegParams& leg, double g, double bandwidth);

  void set_swing(const SwingTrajectory& swing) { swing_ = swing; }
  const SwingTrajectory& swing() const { return swing_; }
  // [phi_hip, phi_knee] (rad) of the swing's reference at time t.
  Vec2 reference(double t) const;
  // tau = (S M^-1 S^T)^-1 (theta''_des + S M^-1 (b + g)) from M qdd + b + g = S^T tau (eq. 2).
  Vec2 torque(const LegState& s, double t) const;
  // m: the longest leg a swing reaches, a twentieth of the leg's range of lengths short of the
  // straight knee (where the joint reference is singular).
  double longest_length() const { return longest_; }

 private:
  const LegParams& leg_;
  double g_, bandwidth_;
  LegLengthRange range_;
  double longest_;
  SwingTrajectory swing_;
};

}  // namespace hoplab
