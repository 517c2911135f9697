#pragma once
// A viability result as traces ready for CSV: one row per state-action pair and one per state.
//
// Pair rows: state (1-based index), the start apex (s for normalized states, y (m), vx (m/s),
// E (J)), the action (alpha (rad), and k (N/m) or dE (J)), the nominal step's next apex
// (y_next (m), vx_next (m/s), s_next), failure (the outcome code below), next_state (the
// 1-based index of the next_cell landing; NaN without one), viable (1 or 0), next_measure; with
// disturbances besides 0, robust_lower, robust_upper, robust_margin (m).
// State rows: state, s, y, vx, E, in_kernel (1 or 0), viable_actions, measure,
// weighted_measure; with disturbances robust_margin, robust_lower, robust_upper (m); with a
// target, target (1 or 0) and capture_steps (NaN beyond the largest N).
//
// The failure column holds the outcome codes of state_action_map.hpp: 0 an apex on the grid,
// > 0 the model's failure (its Failure value), kOffGrid, kRefused, kCellError.
#include <map>
#include <string>

#include "hoplab/analysis/state_action_map.hpp"
#include "hoplab/analysis/viability.hpp"
#include "hoplab/core/trace.hpp"

namespace hoplab {

// The outcome code of pair `pair` on the nominal ground.
int outcome_code(const StateActionMap& map, const ViabilityResult& result, std::size_t state,
                 std::size_t action);
// The name of each code that occurs in the map ({0: "none", 1: "fall", -1: "off_grid", ...}).
std::map<int, std::string> outcome_names(const StateActionMap& map, const ViabilityResult& result);

// The pair rows are filled on `workers` threads (a study's worker count), each its own states.
Trace viability_pair_trace(const StateActionMap& map, const ViabilityResult& result,
                           int workers = 1);
Trace viability_state_trace(const StateActionMap& map, const ViabilityResult& result);

}  // namespace hoplab
