#pragma once
// Ground shapes made of polylines (polyline_terrain.hpp): a slope between two levels and
// flights of stairs, up, down, or up and then down. Risers are vertical profile risers, so the
// edge rules see every stair's nose; an inclined segment is a slope to the contact (its normal
// is perpendicular to the segment) and to the models' closed-form touchdown.
#include <optional>
#include <string>

#include "hoplab/core/parameter_table.hpp"
#include "hoplab/core/polyline_terrain.hpp"

namespace hoplab {

// Flat at h up to `start`, inclined at `angle` (rad, + uphill in +x) over the horizontal
// `length`, flat at h + length tan(angle) after (hop.terrain.slope).
struct SlopeShape {
  double angle = 0.1;   // rad, |angle| < pi/2: no steeper than vertical
  double start = 0.0;   // m
  double length = 1.0;  // m, horizontal
  double h = 0.0;       // m, the ground before the slope
};

// angle, length (required in Lua), start, h: one rule each
template <>
const ParameterTable<SlopeShape>& parameter_table<SlopeShape>();

// The table's rules and the rise within 1e6 m; throws InputError naming the field.
PolylineTerrain slope_terrain(const SlopeShape& shape);

enum class StairsDirection { up, down, up_down };

struct StairsShape {
  double rise = 0.05;  // m, height of each step
  double run = 0.3;    // m, length of each tread
  int count = 5;       // steps of each flight
  double start = 0.0;  // m, x of the first riser
  double h = 0.0;      // m, the ground before the stairs
  StairsDirection direction = StairsDirection::up;
  std::optional<double> landing;  // m, the top's length between the flights of up_down; run
};

// rise, run, count (required in Lua), start, h, direction, landing: one rule each
template <>
const ParameterTable<StairsShape>& parameter_table<StairsShape>();

// `count` risers of `rise` every `run` from `start` (hop.terrain.stairs): up, down, or up and
// then down after a landing, back to h. The table's rules, and the stairs within 1e6 m; throws
// InputError naming the field.
PolylineTerrain stairs_terrain(const StairsShape& shape);
// "up" | "down" | "up_down"
const char* stairs_direction_name(StairsDirection direction);

}  // namespace hoplab
