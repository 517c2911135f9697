#pragma once
// The viability kernel on the grid (Zaytsev, Wu; Heim and Sproewitz): the largest set K of
// states from each of which some action lands in K (by the grid rule of the landing table). It
// is the limit of the standard fixed-point iteration
//   K_0 = every state,  K_{n+1} = {x in K_n : some action's landings all lie in K_n},
// computed here as a worklist (a state leaves when its last action into the set dies; each
// leaving state kills the actions that land on it), in time linear in the map's size. With
// several disturbances, an action must land in K for each of them (the robust kernel).
#include <cstddef>
#include <vector>

#include "hoplab/analysis/grid_rule.hpp"

namespace hoplab {

struct Kernel {
  std::vector<char> inside;  // per state: 1 in the kernel
  std::size_t size = 0;      // states in the kernel
  // Rounds of the fixed-point iteration above until K_{n+1} = K_n, the last (which removes
  // nothing) included: 1 when every state is viable.
  int iterations = 0;
};

// The kernel of the table for the listed disturbances (indices into the table's disturbances;
// the nominal one alone for the plain kernel).
Kernel viability_kernel(const LandingTable& table, const std::vector<std::size_t>& disturbances);

// Per pair (state-major), 1 when every listed disturbance's landing holds cells and all of them
// lie in `set`: with the kernel as the set, the viable state-action set.
std::vector<char> pairs_into(const LandingTable& table, const std::vector<char>& set,
                             const std::vector<std::size_t>& disturbances);

}  // namespace hoplab
