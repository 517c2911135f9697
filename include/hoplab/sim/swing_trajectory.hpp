#pragma once
// The swing of the simulated leg's foot in flight, planned at lift-off: the leg's angle from
// the vertical phi and its length l (CoG to foot, the polar coordinates of posture_at_cog) as
// quintic polynomials in time from the lift-off state (phi, phi', l, l') to the touchdown
// posture (alpha, l0-) at rest, reached a little before the predicted touchdown, with a
// retraction of the length in between so the foot passes a clearance above the highest ground
// under the swing. The CoG is ballistic in flight, so the foot's height over the swing is known
// when it is planned.
#include "hoplab/leg/params.hpp"

namespace hoplab {

// One coordinate's quintic from (p0, v0, a0) at s = 0 to (p1, 0, 0) at s = 1.
struct Quintic {
  double c[6] = {0, 0, 0, 0, 0, 0};
  static Quintic between(double p0, double v0, double a0, double p1);
  double value(double s) const;
};

// Where the swing starts and must end, and what it must clear.
struct SwingSpec {
  double t0 = 0;                     // s, when it starts
  Vec2 cog = Vec2::Zero();           // CoG position at t0 (m)
  Vec2 cog_velocity = Vec2::Zero();  // m/s
  double g = 9.81;
  double phi = 0, phi_rate = 0;         // the leg at t0 (rad, rad/s)
  double l = 0.3, l_rate = 0;           // m, m/s
  double alpha = 0, l_touchdown = 0.3;  // the touchdown posture
  double touchdown_height = 0;          // m, the ground where the foot is expected to land
  double ground = 0;                    // m, the highest ground under the swing
  double clearance = 0.02;              // m
  double l_shortest = 0.1;              // m, the shortest length the swing may retract to
  double l_longest = 0.4;               // m, the longest it may reach (short of the straight knee)
};

struct LegPolar {
  double phi = 0, l = 0;
};

class SwingTrajectory {
 public:
  // A swing that holds the posture (alpha, l) from the start.
  static SwingTrajectory hold(double alpha, double l);
  static SwingTrajectory plan(const SwingSpec& spec);

  LegPolar at(double t) const;               // the reference at time t (held after the swing's end)
  SwingTrajectory shifted(double dt) const;  // the same swing dt later
  double end_time() const { return t0_ + duration_; }
  double retraction() const { return retraction_; }

 private:
  double t0_ = 0, duration_ = 0, retraction_ = 0;
  Quintic phi_, l_;
};

// The time after spec.t0 at which the ballistic CoG is l_touchdown cos(alpha) above
// touchdown_height while falling; NaN when it never comes that low.
double time_to_touchdown(const SwingSpec& spec);

}  // namespace hoplab
