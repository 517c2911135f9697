#include "hoplab/sim/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoplab {
namespace {

// The swing reaches the touchdown posture at this part of the predicted flight to touchdown.
constexpr double kSwingPart = 0.85;
// The clearance is kept over this middle part of the swing (its ends are at the ground).
constexpr double kClearFrom = 0.25, kClearTo = 0.75;

// The retraction's shape: 1 at mid-swing, 0 with zero slope at either end.
double bump(double s) {
  return 16 * s * s * (1 - s) * (1 - s);
}

// The length from the lift-off length and rate to l_touchdown. A leg still extending fast at
// lift-off would overshoot towards the straight knee: its starting rate is then reduced until
// the profile stays within l_longest.
Quintic length_profile(const SwingSpec& spec, double T) {
  double rate = spec.l_rate * T;
  for (int attempt = 0;; ++attempt) {
    const Quintic q = Quintic::between(spec.l, rate, 0, spec.l_touchdown);
    double longest = 0;
    for (double s = 0; s <= 1; s += 0.02) longest = std::max(longest, q.value(s));
    if (longest <= std::max(spec.l_longest, spec.l) || attempt == 20 || rate <= 0) return q;
    rate *= 0.7;
  }
}

}  // namespace

Quintic Quintic::between(double p0, double v0, double a0, double p1) {
  // p(1) = p1, p'(1) = p''(1) = 0 for p = c0 + c1 s + ... + c5 s^5 with c0, c1, c2 from s = 0.
  const double A = p1 - p0 - v0 - a0 / 2, B = -v0 - a0, C = -a0;
  Quintic q;
  q.c[0] = p0;
  q.c[1] = v0;
  q.c[2] = a0 / 2;
  q.c[3] = 10 * A - 4 * B + C / 2;
  q.c[4] = -15 * A + 7 * B - C;
  q.c[5] = 6 * A - 3 * B + C / 2;
  return q;
}

double Quintic::value(double s) const {
  double v = 0;
  for (int i = 5; i >= 0; --i) v = v * s + c[i];
  return v;
}

double time_to_touchdown(const SwingSpec& spec) {
  const double drop =
      spec.cog.y() - spec.touchdown_height - spec.l_touchdown * std::cos(spec.alpha);
  const double vy = spec.cog_velocity.y();
  const double discriminant = vy * vy + 2 * spec.g * drop;
  if (!(discriminant >= 0)) return std::numeric_limits<double>::quiet_NaN();
  return (vy + std::sqrt(discriminant)) / spec.g;
}

SwingTrajectory SwingTrajectory::hold(double alpha, double l) {
  SwingTrajectory swing;
  swing.phi_ = Quintic::between(alpha, 0, 0, alpha);
  swing.l_ = Quintic::between(l, 0, 0, l);
  return swing;
}

SwingTrajectory SwingTrajectory::plan(const SwingSpec& spec) {
  double flight = time_to_touchdown(spec);
  if (!(flight > 0)) flight = 2 * std::max(spec.cog_velocity.y(), 0.0) / spec.g;
  SwingTrajectory swing;
  swing.t0_ = spec.t0;
  swing.duration_ = std::max(kSwingPart * flight, 1e-3);
  const double T = swing.duration_;
  swing.phi_ = Quintic::between(spec.phi, spec.phi_rate * T, 0, spec.alpha);
  swing.l_ = length_profile(spec, T);
  // The least retraction that keeps foot y = cog y - l cos(phi) a clearance above the ground
  // over the middle of the swing, and the most that keeps l above the shortest length.
  double needed = 0, most = std::numeric_limits<double>::infinity();
  for (double s = kClearFrom; s <= kClearTo + 1e-9; s += 0.05) {
    const double t = s * T, b = bump(s), c = std::cos(swing.phi_.value(s));
    const double cog_y = spec.cog.y() + spec.cog_velocity.y() * t - 0.5 * spec.g * t * t;
    const double l = swing.l_.value(s);
    needed = std::max(needed, (l * c - (cog_y - spec.ground - spec.clearance)) / (b * c));
    most = std::min(most, (l - spec.l_shortest) / b);
  }
  swing.retraction_ = std::clamp(needed, 0.0, std::max(most, 0.0));
  return swing;
}

SwingTrajectory SwingTrajectory::shifted(double dt) const {
  SwingTrajectory swing = *this;
  swing.t0_ += dt;
  return swing;
}

LegPolar SwingTrajectory::at(double t) const {
  // Before its start the polynomials go on smoothly (the rates at the start come out right); at
  // its end the swing has stopped, so it holds.
  const double s = duration_ > 0 ? std::min((t - t0_) / duration_, 1.0) : 1.0;
  return {phi_.value(s), l_.value(s) - retraction_ * bump(s)};
}

}  // namespace hoplab
