#pragma once
// Robustness to the ground (terrain_disturbance): a state-action pair tolerates a disturbance d
// when its step, with the ground of that stance raised by d (lowered for d < 0), still lands in
// the kernel of the nominal ground, on which the following stances are again. For each pair and
// state this gives the largest disturbance range tolerated; for each range r on the grid (the
// distinct |d|), the robustly viable pairs and states (those tolerating every |d| <= r at the
// next stance) and the robust kernel (states that can tolerate every |d| <= r at every stance:
// the kernel of the disturbed map, viability_kernel with all those disturbances).
#include <cstddef>
#include <vector>

#include "hoplab/analysis/grid_rule.hpp"
#include "hoplab/analysis/viability_kernel.hpp"

namespace hoplab {

struct DisturbanceRange {
  double lower = NAN, upper = NAN;  // m: the widest grid interval around 0 tolerated throughout
  double margin = NAN;  // m: the largest grid |d| = r with every |d'| <= r tolerated (0: only
                        // the nominal ground); all NaN when even the nominal step is not viable
};

struct RobustSet {
  double range = 0.0;      // r (m): disturbances in [-r, r]
  std::size_t pairs = 0;   // pairs tolerating every grid disturbance |d| <= r
  std::size_t states = 0;  // states with such a pair
  Kernel kernel;           // the robust kernel for |d| <= r at every stance
};

struct TerrainRobustness {
  std::vector<DisturbanceRange> pairs;   // state-major
  std::vector<DisturbanceRange> states;  // the best action's: the largest margin (ties: the
                                         // widest interval, then the first action)
  std::vector<RobustSet> sets;           // ascending range, one per distinct |d| > 0
};

// `disturbances` are the table's (ascending, containing 0 at index `nominal`), `kernel` the
// nominal kernel. Grid values whose |d| agree within 1e-9 of the largest |d| count as one range.
TerrainRobustness terrain_robustness(const LandingTable& table,
                                     const std::vector<double>& disturbances, std::size_t nominal,
                                     const Kernel& kernel);

}  // namespace hoplab
