#pragma once
// The explanation of a hop without a plan (include/hoplab/plan/infeasibility.hpp), from the
// search that found none (private to src/plan).
#include <vector>

#include "hoplab/plan/infeasibility.hpp"
#include "plan_search.hpp"

namespace hoplab {

// `scanned`: the grid's probes at the hop's energy change; `roots`: the exact roots among them
// (safe or not). Probes more controls (the tolerances that would do).
Infeasibility explain_infeasible(PlanSearch& search, const std::vector<Probe>& roots,
                                 const std::vector<Probe>& scanned);

}  // namespace hoplab
