#pragma once
// A random terrain mixing the other kinds (hop.terrain.mixed): segments of equal length, each
// level ground, a step, a slope, a gap or a short flight of stairs, chosen and sized by a 64-bit
// Mersenne Twister seeded with `seed`, so the same seed gives the same terrain on every machine.
// A kind whose size is 0 is left out; the first segment is level (the run-up).
#include <cstdint>

#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/core/parameter_table.hpp"

namespace hoplab {

struct MixedTerrainShape {
  std::uint64_t seed = 1;
  double length = 10.0;      // m, the mixed part, from x = 0
  double segment = 1.0;      // m, the length of each segment
  double max_height = 0.05;  // m, a step's height is uniform in [-max_height, max_height]
  double max_slope = 0.15;   // rad, a slope's angle is uniform in [-max_slope, max_slope]
  double max_gap = 0.2;      // m, a gap's width is uniform in [max_gap / 2, max_gap], centred
  double stair_rise = 0.04;  // m, each stair's rise (a flight goes up or down, as drawn)
  double stair_run = 0.25;   // m, each stair's tread
};

// seed (a whole number in [0, 2^53]), length (required in Lua), segment, max_height, max_slope,
// max_gap, stair_rise, stair_run: one rule each
template <>
const ParameterTable<MixedTerrainShape>& parameter_table<MixedTerrainShape>();

// The table's rules and, between fields: at most 1e5 segments, max_slope below pi/2, max_gap at
// most segment / 2, stair_run at most segment and at least length / 1e6 (with stairs); throws
// InputError naming the field. origin() records the shape.
GappedTerrain mixed_terrain(const MixedTerrainShape& shape);

}  // namespace hoplab
