#pragma once
// N-step capture sets: the states from which some sequence of actions reaches a target set of
// states in at most N steps (by the grid rule of the landing table, on the nominal ground):
//   C_0 = target,  C_n = C_{n-1} + {x : some action's landings all lie in C_{n-1}}.
// C_1 minus the target is where a dead-beat planner (eq. 18) finds a one-step solution.
#include <cstddef>
#include <vector>

#include "hoplab/analysis/grid_rule.hpp"

namespace hoplab {

// Per state, the fewest steps to the target (0 in it), or -1 when more than max_steps are
// needed or it is never reached. `target` holds one flag per state.
std::vector<int> capture_steps(const LandingTable& table, std::size_t disturbance,
                               const std::vector<char>& target, int max_steps);

}  // namespace hoplab
