#pragma once
// The ODE world of the articulated leg (docs/ARCHITECTURE.md: leg in the world x-y plane, hinge
// axes along z, gravity (0, -g, 0)): rigid bodies for the main body, thigh and shank with the
// masses, CoM positions and inertias of LegParams; hip and knee hinges driven by
// dJointAddHingeTorque; the main body's orientation held by a world-fixed angular motor (zero
// rate about x, y, z) and reset to the identity after every step (fixed pitch); the foot point
// at the shank's end. The ground is an ODE contact joint at the foot point for each step in
// which the foot touches (the caller finds the contact in closed form, terrain_contact.hpp):
// unilateral (it pushes, never pulls), plastic (no bounce), with Coulomb friction mu, so the
// foot sticks inside the friction cone and slides on its edge; ODE's velocity-level contact
// gives the touchdown impulse of eq. 5 where it lies in the cone and a sliding impact where it
// does not. ODE's own friction pyramid (dContactApprox1) bounds the friction by mu times the
// normal force of its LCP before the friction rows enter, which can be far from the final one
// when the leg pushes sideways; so the friction bound is a force (dContactApprox0) found by
// repeating the step until it is mu times the step's normal force (a fixed point, a few passes
// where the foot slides, one where it sticks). In the plane the pyramid is the cone: its second
// direction is z, along which nothing pushes. The CFM is ODE's double default, 1e-10.
#include <memory>
#include <vector>

#include "hoplab/leg/params.hpp"

namespace hoplab {

// Generalised coordinates and rates of the leg (params.hpp) read from the bodies.
struct LegState {
  Vec4 q;
  Vec4 qd;
};

// Positions, orientations and velocities of the three bodies, to repeat a step.
struct BodySnapshot {
  double values[3][13];  // position, quaternion, linear and angular velocity
};

// The ground touching the foot point during a step.
struct GroundContact {
  Vec2 normal;   // unit surface normal out of the ground
  double depth;  // m, how far the foot point is inside the (lowered) surface; <= 0 outside
  double mu;     // Coulomb friction coefficient
};

class LegWorld {
 public:
  LegWorld(const LegParams& leg, double g);
  ~LegWorld();
  LegWorld(const LegWorld&) = delete;
  LegWorld& operator=(const LegWorld&) = delete;

  // Places the bodies at (q, qd), with no ground contact.
  void set_state(const Vec4& q, const Vec4& qd);
  LegState state() const;
  // The joint rates (hip, knee) of state().qd without its angles (rad/s).
  Vec2 joint_rates() const;
  // Centre of gravity of the three bodies (mass-weighted) and its velocity: the simulated CoG,
  // free of the joint drift that the analytic cog_position(q) would carry.
  Vec2 cog_position() const;
  Vec2 cog_velocity() const;
  Vec2 foot_position() const;
  Vec2 foot_velocity() const;
  // Kinetic energy summed over the three bodies (translation and rotation).
  double kinetic_energy() const;

  // One dWorldStep of dt with joint torques tau = [tau_hip, tau_knee] (positive
  // counter-clockwise on the distal body) and the ground's contacts on the foot (none in the
  // air, two in a corner); then the pitch correction of the main body.
  void step(double dt, const Vec2& tau, const std::vector<GroundContact>& ground = {});
  BodySnapshot snapshot() const;
  void restore(const BodySnapshot& snapshot);
  // The snapshot moved by `shift` (m) with `dvx` (m/s) added to every body's x velocity.
  static BodySnapshot moved(const BodySnapshot& snapshot, const Vec2& shift, double dvx);

  // Force of the ground on the foot during the last step (zero when it had no contact).
  Vec2 foot_force() const;
  // The last step's contact slid: a friction force was on the cone, mu times its normal force.
  bool foot_sliding() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoplab
