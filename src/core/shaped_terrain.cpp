#include "hoplab/core/shaped_terrain.hpp"

#include <cmath>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {

template <>
const ParameterTable<SlopeShape>& parameter_table<SlopeShape>() {
  static const ParameterTable<SlopeShape> table = {
      required(number_field("angle", &SlopeShape::angle, "rad",
                            Rule::open(-std::acos(0.0), std::acos(0.0), "-pi/2", "pi/2"),
                            "inclination, + uphill in +x")),
      required(number_field("length", &SlopeShape::length, "m", Rule::open_closed(0, kMaxPosition),
                            "horizontal length of the slope")),
      number_field("start", &SlopeShape::start, "m", Rule::closed(-kMaxPosition, kMaxPosition),
                   "where the slope starts"),
      number_field("h", &SlopeShape::h, "m", Rule::closed(-kMaxPosition, kMaxPosition),
                   "ground height before the slope")};
  return table;
}

PolylineTerrain slope_terrain(const SlopeShape& s) {
  check_fields(parameter_table<SlopeShape>(), s);
  const double rise = s.length * std::tan(s.angle);
  if (!(std::fabs(rise) <= kMaxPosition))
    throw InputError(
        "angle",
        "a rise length tan(angle) within 1e6 m (length = " + format_number(s.length) + " m)",
        format_number(s.angle));
  return PolylineTerrain({{s.start, s.h}, {s.start + s.length, s.h + rise}})
      .made_by({{"kind", "slope"},
                {"angle", s.angle},
                {"start", s.start},
                {"length", s.length},
                {"h", s.h}});
}

const char* stairs_direction_name(StairsDirection direction) {
  const ParameterField<StairsShape>* field =
      find_field(parameter_table<StairsShape>(), "direction");
  return field->choices.at(static_cast<std::size_t>(direction)).c_str();
}

template <>
const ParameterTable<StairsShape>& parameter_table<StairsShape>() {
  static const ParameterTable<StairsShape> table = {
      required(number_field("rise", &StairsShape::rise, "m", Rule::open_closed(0, 10),
                            "height of each stair")),
      required(
          number_field("run", &StairsShape::run, "m", Rule::positive(), "length of each tread")),
      required(integer_field("count", &StairsShape::count, Rule::whole(1, 1e5),
                             "stairs of each flight")),
      number_field("start", &StairsShape::start, "m", Rule::closed(-kMaxPosition, kMaxPosition),
                   "x of the first riser"),
      number_field("h", &StairsShape::h, "m", Rule::closed(-kMaxPosition, kMaxPosition),
                   "ground height before the stairs"),
      choice_field("direction", &StairsShape::direction, {"up", "down", "up_down"},
                   "up, down, or up then down back to h"),
      optional_field("landing", &StairsShape::landing, "m", Rule::positive(), "run",
                     "length of the top between the flights of up_down")};
  return table;
}

namespace {

void check_stairs(const StairsShape& s) {
  check_fields(parameter_table<StairsShape>(), s);
  const int flights = s.direction == StairsDirection::up_down ? 2 : 1;
  if (!(flights * s.count * s.run + s.landing.value_or(s.run) <= kMaxPosition))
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
      x += s.landing.value_or(s.run);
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
                {"landing", s.landing.value_or(s.run)}});
}

}  // namespace hoplab
