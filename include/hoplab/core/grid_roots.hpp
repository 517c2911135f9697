#pragma once
// Every root of a function sampled on a grid: sign changes between finite neighbours, refined
// with TOMS 748 (Boost.Math). A non-finite value (a failed step, say) drops its brackets, and a
// failure inside a bracket drops that bracket. Used by the apex-map analysis and the planner.
#include <functional>
#include <vector>

namespace hoplab {

// `values` holds f at each grid point. Roots are refined until the bracket is narrower than
// `width`; exact zeros at grid points count once. Ascending along the grid.
std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const std::vector<double>& values,
                               double width);

// Evaluates f on the grid first (polling Ctrl-C at each point), then as above.
std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, double width);

}  // namespace hoplab
