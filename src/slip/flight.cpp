#include "hoplab/slip/flight.hpp"

#include <cmath>

namespace hoplab {

TouchdownOutcome flight_to_touchdown(const Apex& apex, double alpha, double l0, double g,
                                     const Terrain& terrain, double horizon) {
  TouchdownOutcome out;
  double dx = l0 * std::sin(alpha), dy = l0 * std::cos(alpha);
  BallisticPath foot{apex.x + dx, apex.y - dy, apex.vx, 0.0, g};
  if (foot.y0 <= terrain.height(foot.x0)) {
    out.failure = Failure::apex_below_touchdown;
    return out;
  }
  auto t = terrain.first_contact(foot, 0.0, horizon);
  if (!t) {
    out.failure = Failure::no_touchdown;
    return out;
  }
  EventState& s = out.state;
  s.t = *t;
  s.foot_x = foot.x(*t);
  s.foot_y = foot.y(*t);
  s.x = s.foot_x - dx;
  s.y = s.foot_y + dy;
  s.vx = apex.vx;
  s.vy = -g * *t;
  return out;
}

ApexOutcome flight_to_apex(const EventState& liftoff, double g) {
  ApexOutcome out;
  if (!(liftoff.vy > 0)) {
    out.failure = Failure::no_apex;
    return out;
  }
  out.rise_time = liftoff.vy / g;
  out.apex.x = liftoff.x + liftoff.vx * out.rise_time;
  out.apex.y = liftoff.y + liftoff.vy * liftoff.vy / (2 * g);
  out.apex.vx = liftoff.vx;
  return out;
}

}  // namespace hoplab
