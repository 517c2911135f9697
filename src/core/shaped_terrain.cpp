#include "hoplab/core/shaped_terrain.hpp"

#include <cmath>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {

PolylineTerrain slope_terrain(double angle, double start, double length, double h) {
  const double half_pi = std::acos(0.0);
  if (!(std::fabs(angle) < half_pi))
    throw InputError("angle", "in (-pi/2, pi/2) (a slope no steeper than vertical)",
                     format_number(angle));
  require_positive("length", length);
  if (!(std::fabs(start) <= kMaxPosition))
    throw InputError("start", "within [-1e6, 1e6] m", format_number(start));
  if (!(length <= kMaxPosition)) throw InputError("length", "<= 1e6 m", format_number(length));
  if (!(std::fabs(h) <= kMaxPosition))
    throw InputError("h", "within [-1e6, 1e6] m", format_number(h));
  const double rise = length * std::tan(angle);
  if (!(std::fabs(rise) <= kMaxPosition))
    throw InputError(
        "angle", "a rise length tan(angle) within 1e6 m (length = " + format_number(length) + " m)",
        format_number(angle));
  return PolylineTerrain({{start, h}, {start + length, h + rise}})
      .made_by(
          {{"kind", "slope"}, {"angle", angle}, {"start", start}, {"length", length}, {"h", h}});
}

const char* stairs_direction_name(StairsDirection direction) {
  switch (direction) {
    case StairsDirection::up:
      return "up";
    case StairsDirection::down:
      return "down";
    case StairsDirection::up_down:
      return "up_down";
  }
  return "up";
}

namespace {

void check_stairs(const StairsShape& s) {
  require_positive("rise", s.rise);
  if (!(s.rise <= 10)) throw InputError("rise", "<= 10 m", format_number(s.rise));
  require_positive("run", s.run);
  if (!(s.count >= 1 && s.count <= 100000))
    throw InputError("count", "a whole number in [1, 1e5]", std::to_string(s.count));
  require_positive("landing", s.landing);
  if (!(std::fabs(s.start) <= kMaxPosition))
    throw InputError("start", "within [-1e6, 1e6] m", format_number(s.start));
  if (!(std::fabs(s.h) <= kMaxPosition))
    throw InputError("h", "within [-1e6, 1e6] m", format_number(s.h));
  const int flights = s.direction == StairsDirection::up_down ? 2 : 1;
  if (!(flights * s.count * s.run + s.landing <= kMaxPosition))
    throw InputError("run", "stairs within 1e6 m (count run + landing)", format_number(s.run));
}

}  // namespace

PolylineTerrain stairs_terrain(const StairsShape& s) {
  check_stairs(s);
  std::vector<TerrainVertex> vertices;
  double x = s.start, h = s.h;
  // One flight: a riser of `sign` rise at x, then a tread of run, `count` times; the last tread
  // is left open (the ground beyond the last vertex is level).
  auto flight = [&](double sign) {
    for (int i = 0; i < s.count; ++i) {
      if (i > 0) x += s.run;
      vertices.push_back({x, h});
      h += sign * s.rise;
      vertices.push_back({x, h});
    }
  };
  if (s.direction == StairsDirection::down) {
    flight(-1);
  } else {
    flight(+1);
    if (s.direction == StairsDirection::up_down) {
      x += s.landing;
      flight(-1);
    }
  }
  return PolylineTerrain(std::move(vertices))
      .made_by({{"kind", "stairs"},
                {"rise", s.rise},
                {"run", s.run},
                {"count", s.count},
                {"start", s.start},
                {"h", s.h},
                {"direction", stairs_direction_name(s.direction)},
                {"landing", s.landing}});
}

}  // namespace hoplab
