#pragma once
// How much choice a state leaves (Heim and Sproewitz 2019; vibly's S_M and Q_M):
// - the measure of a state: the fraction of its actions that are viable (land in the kernel);
// - the measure of the state an action leads to (Q_M), the mean over the cells it lands in, 0
//   for an action that is not viable: it tells a robust action (into a state with many viable
//   choices) from a sensitive one (into a state on the kernel's edge);
// - the measure-weighted measure of a state: the mean of that over its actions.
#include <cstddef>
#include <vector>

#include "hoplab/analysis/grid_rule.hpp"

namespace hoplab {

struct ViabilityMeasure {
  std::vector<double> measure;           // per state, in [0, 1]
  std::vector<double> next_measure;      // per pair (state-major), in [0, 1]
  std::vector<double> weighted_measure;  // per state, in [0, 1]
};

// From the viable pairs (viability_kernel.hpp: pairs_into the kernel) and the landings of the
// `disturbance` (the nominal one).
ViabilityMeasure viability_measure(const LandingTable& table, const std::vector<char>& viable,
                                   std::size_t disturbance);

}  // namespace hoplab
