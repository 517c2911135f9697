#pragma once
// Filling a state-action map from a model through the cell engine (engine/cell_engine.hpp):
// one cell per state, whose worker (with its own data of the model) steps from the state's apex at x
// with every action, on the nominal ground and on the ground raised by each disturbance. So the
// map is the same for any number of workers or MPI ranks, progress, Ctrl-C and checkpoints
// behave as in every study, and a state whose steps raise is either the end of the study or,
// with OnError::record, a failed cell whose transitions are `cell_error`.
#include <memory>
#include <string>
#include <vector>

#include "hoplab/analysis/state_action_map.hpp"
#include "hoplab/core/terrain.hpp"
#include "hoplab/engine/cell_engine.hpp"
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

// The study of the problem (checked first): cells are states, keyed by `state` (1-based) and
// the state's coordinates; each cell gives one row per (action, disturbance), action-major, of
// alpha, k or dE, d (m), y_next (m), vx_next (m/s) and outcome (0 an apex, > 0 the model's
// Failure, viability_trace.hpp's kRefused for a command the model refused from that apex). The
// problem's model and terrain must outlive the study.
Study viability_study(const ViabilityProblem& problem);

// The map from a finished study. InputError when the model refused every transition (with its
// reason); states of failed cells have cell_error transitions.
StateActionMap state_action_map(const ViabilityProblem& problem, const StudyResult& result);

// viability_study, run_study and state_action_map in one: Interrupted when Ctrl-C stopped the
// study, std::runtime_error naming the cell when one failed under OnError::stop.
StateActionMap compute_state_action_map(const ViabilityProblem& problem,
                                        const EngineOptions& options = {});

// The model's reason for refusing the first refused transition (stepped again), or "".
std::string refusal_reason(const ViabilityProblem& problem, const StateActionMap& map);

}  // namespace hoplab
