#pragma once
// Every root of a function sampled on a grid: sign changes between finite neighbours, refined
// with TOMS 748 (Boost.Math). A non-finite value (a failed step, say) drops its brackets, and a
// failure inside a bracket drops that bracket. Used by the apex-map analysis and the planner.
#include <cmath>
#include <functional>
#include <vector>

namespace hoplab {

struct RootTolerance {
  double width = 0.0;     // a bracket narrower than this is refined (absolute) ...
  double relative = 0.0;  // ... or narrower than relative * |x| (for log-scaled variables)
  // A sign change can be a jump of f rather than a root (a step that changes its failure mode
  // or foothold): a refined point where |f| exceeds this is dropped. Infinity keeps every one.
  double max_residual = INFINITY;
};

// `values` holds f at each grid point. Brackets are refined to the tolerance (never below a few
// ulps of x); exact zeros at grid points count once. Ascending along the grid.
std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const std::vector<double>& values,
                               const RootTolerance& tolerance);
std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const std::vector<double>& values,
                               double width);

// Evaluates f on the grid first (polling Ctrl-C at each point), then as above.
std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const RootTolerance& tolerance);
std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, double width);

}  // namespace hoplab
