#include "hoplab/core/grid_roots.hpp"

#include <boost/math/tools/roots.hpp>
#include <cmath>

#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {
struct FailedInside {};  // f failed inside a bracket: the bracket is dropped
}  // namespace

std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, double width) {
  std::vector<double> values(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    poll_interrupt();  // scans can be long: Ctrl-C stops them
    values[i] = f(grid[i]);
  }
  return grid_roots(f, grid, values, width);
}

std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const std::vector<double>& values,
                               double width) {
  auto checked = [&](double x) {
    double v = f(x);
    if (!std::isfinite(v)) throw FailedInside{};
    return v;
  };
  auto narrow = [width](double a, double b) { return std::abs(b - a) <= width; };
  std::vector<double> roots;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (values[i] == 0) {
      roots.push_back(grid[i]);
      continue;
    }
    if (i + 1 == grid.size() || !std::isfinite(values[i]) || !std::isfinite(values[i + 1]) ||
        values[i + 1] == 0 || (values[i] < 0) == (values[i + 1] < 0))
      continue;
    try {
      boost::uintmax_t iterations = 100;
      auto bracket = boost::math::tools::toms748_solve(checked, grid[i], grid[i + 1], values[i],
                                                       values[i + 1], narrow, iterations);
      roots.push_back(0.5 * (bracket.first + bracket.second));
    } catch (const FailedInside&) {
    }
  }
  return roots;
}

}  // namespace hoplab
