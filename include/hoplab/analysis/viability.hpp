#pragma once
// The viability analysis of a state-action map: the landings by the grid rule, the viability
// kernel and the viable state-action set, the measures, the robustness to the ground of the
// next stance and, for a target apex, the N-step capture sets.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "hoplab/analysis/capture_sets.hpp"
#include "hoplab/analysis/grid_rule.hpp"
#include "hoplab/analysis/state_action_map.hpp"
#include "hoplab/analysis/terrain_robustness.hpp"
#include "hoplab/analysis/viability_kernel.hpp"
#include "hoplab/analysis/viability_measure.hpp"

namespace hoplab {

struct ViabilitySettings {
  GridRule rule = GridRule::next_cell;
  std::optional<std::array<double, 2>> target;  // grid coordinates of a target apex
  int capture_steps = 5;                        // N of the largest capture set
};

struct ViabilityResult {
  GridRule rule = GridRule::next_cell;
  LandingTable landings;
  Kernel kernel;             // nominal ground
  std::vector<char> viable;  // per pair (state-major): lands in the kernel
  std::size_t viable_pairs = 0;
  ViabilityMeasure measure;
  TerrainRobustness robustness;  // its sets are empty without disturbances besides 0
  std::vector<char> target;      // per state, with a target: its cells
  std::vector<int> capture;      // per state, with a target: steps to it (capture_steps.hpp)
  std::size_t refused = 0;       // transitions the model refused
};

// InputError("target", ...) when the target lands on no cell of the grid, or capture_steps is
// not in [1, 1000].
ViabilityResult analyze_viability(const StateActionMap& map, const ViabilitySettings& settings);

}  // namespace hoplab
