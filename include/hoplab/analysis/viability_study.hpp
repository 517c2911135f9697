#pragma once
// Filling a state-action map from a model: one step from every state of the grid (its apex at
// x), with every action, on the nominal ground and on the ground raised by each disturbance.
// A state is a cell: its steps run on one worker with its own model copy, so the map is the
// same for any thread count.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hoplab/analysis/state_action_map.hpp"
#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

struct ViabilityProblem {
  const StepModel* model = nullptr;
  std::shared_ptr<const Terrain> terrain;  // the nominal ground; nullptr: flat at 0
  double x = 0.0;                          // m: the apex x every step starts from
  StateGrid states;
  ActionGrid actions;
  std::vector<double> disturbances = {0.0};  // m: ground offsets of the stance; contains 0
};

// InputError for bad grids (viability_grid.hpp), an energy change (dE) on a model that takes
// none or on states at a fixed energy level, or a map larger than kMaxViabilityBytes.
void check_problem(const ViabilityProblem& problem);

struct MapOptions {
  int threads = 0;  // 0: every core; one thread when the model or terrain is not thread_safe()
  // Called on the calling thread after cells finish: (cells done, cells in all).
  std::function<void(std::size_t, std::size_t)> progress;
};

// Checks the problem, then steps every transition. A step that fails is its failure; one the
// model refuses (InputError: an energy change the leg cannot store from that state) is
// `refused`. When every transition is refused the model's reason is an InputError. Ctrl-C
// (poll_interrupt, once per state) throws Interrupted.
StateActionMap compute_state_action_map(const ViabilityProblem& problem,
                                        const MapOptions& options = {});

// The model's reason for refusing the first refused transition (stepped again), or "".
std::string refusal_reason(const ViabilityProblem& problem, const StateActionMap& map);

}  // namespace hoplab
