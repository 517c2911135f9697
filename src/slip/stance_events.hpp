#pragma once
// Event functions of the stance phase, shared by both integrators (private to src/slip).
#include <cmath>

#include "hoplab/slip/stance.hpp"

namespace hoplab::stance_events {

constexpr StanceEnd all[] = {StanceEnd::liftoff, StanceEnd::fall, StanceEnd::reversal};

// Zero at the event: lift-off l - l0 (rising), fall ry (falling), reversal vx (falling).
inline double value(StanceEnd e, const StanceProblem& p, const StanceState& s) {
  switch (e) {
    case StanceEnd::liftoff:
      return std::sqrt(s[0] * s[0] + s[1] * s[1]) - p.spring.rest_length();
    case StanceEnd::fall:
      return s[1];
    case StanceEnd::reversal:
      return s[2];
    default:
      return 0.0;
  }
}

inline double rate(StanceEnd e, const StanceProblem& p, const StanceState& s) {
  StanceState ds;
  stance_rhs(p, s, ds);
  switch (e) {
    case StanceEnd::liftoff:
      return (s[0] * s[2] + s[1] * s[3]) / std::sqrt(s[0] * s[0] + s[1] * s[1]);
    case StanceEnd::fall:
      return ds[1];
    case StanceEnd::reversal:
      return ds[2];
    default:
      return 0.0;
  }
}

// True when the event function has crossed in its direction (lift-off upward, others downward).
inline bool crossed(StanceEnd e, double v) {
  return e == StanceEnd::liftoff ? v > 0 : v < 0;
}

inline bool finite(const StanceState& s) {
  return std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) && std::isfinite(s[3]);
}

// Relative slack of "at rest length" at touchdown: the rounding of |CoG - foot|.
constexpr double rest_length_slack = 1e-12;

// An event already under way at touchdown (the leg extending from its rest length, the CoG at
// or below the foot, or moving backwards) ends the stance at t = 0. A leg that starts shorter
// than its rest length (SLIPic's pre-compression) pushes until it is back there.
inline bool at_start(StanceEnd e, const StanceProblem& p) {
  const StanceState& s = p.start;
  if (e == StanceEnd::liftoff)
    return rate(e, p, s) >= 0 && value(e, p, s) >= -rest_length_slack * p.spring.rest_length();
  return value(e, p, s) < 0 || (e == StanceEnd::fall && s[1] == 0);
}

}  // namespace hoplab::stance_events
