#pragma once
// The ODE world of the articulated leg (docs/ARCHITECTURE.md: leg in the world x-y plane, hinge axes along
// z, gravity (0, -g, 0)): rigid bodies for the main body, thigh and shank with the masses, CoM
// positions and inertias of LegParams; hip and knee hinges driven by dJointAddHingeTorque; the
// main body's orientation held by a world-fixed angular motor (zero rate about x, y, z) and
// reset to the identity after every step (fixed pitch); the foot point at the shank's end. In
// stance a ball joint pins the foot point to the world (a plastic, no-slip contact: ODE's
// velocity-level constraint applies the impulse of eq. 5 in the step after touchdown) and
// reports its force through joint feedback. The CFM is ODE's double default, 1e-10. The world
// has no collision geometry: the foot meets the terrain in closed form (terrain_contact.hpp).
#include <memory>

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

class LegWorld {
 public:
  LegWorld(const LegParams& leg, double g);
  ~LegWorld();
  LegWorld(const LegWorld&) = delete;
  LegWorld& operator=(const LegWorld&) = delete;

  // Places the bodies at (q, qd) and releases a pinned foot.
  void set_state(const Vec4& q, const Vec4& qd);
  LegState state() const;
  // Centre of gravity of the three bodies (mass-weighted) and its velocity: the simulated CoG,
  // free of the joint drift that the analytic cog_position(q) would carry.
  Vec2 cog_position() const;
  Vec2 cog_velocity() const;
  Vec2 foot_position() const;
  Vec2 foot_velocity() const;
  // Kinetic energy summed over the three bodies (translation and rotation).
  double kinetic_energy() const;

  // Joint torques [tau_hip, tau_knee] for the next step (positive counter-clockwise on the
  // distal body).
  void apply_torques(const Vec2& tau);
  // One dWorldStep of dt, then the pitch correction of the main body.
  void step(double dt);
  BodySnapshot snapshot() const;
  void restore(const BodySnapshot& snapshot);  // the foot pin is left as it is

  // Ball joint between the shank and the world at the current foot point; the next step's
  // velocity-level constraint stops the foot, the plastic impact of eq. 5.
  void pin_foot();
  void release_foot();
  // Force of the ground on the foot during the last step (joint feedback; zero unpinned).
  Vec2 foot_force() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoplab
