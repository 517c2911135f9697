#include "hoplab/core/grid_roots.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <limits>

#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {
struct FailedInside {};  // f failed inside a bracket: the bracket is dropped
}  // namespace

std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const RootTolerance& tolerance) {
  std::vector<double> values(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    poll_interrupt();  // scans can be long: Ctrl-C stops them
    values[i] = f(grid[i]);
  }
  return grid_roots(f, grid, values, tolerance);
}

std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, double width) {
  return grid_roots(f, grid, RootTolerance{width});
}

std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const std::vector<double>& values,
                               double width) {
  return grid_roots(f, grid, values, RootTolerance{width});
}

std::vector<double> grid_roots(const std::function<double(double)>& f,
                               const std::vector<double>& grid, const std::vector<double>& values,
                               const RootTolerance& tolerance) {
  auto checked = [&](double x) {
    double v = f(x);
    if (!std::isfinite(v)) throw FailedInside{};
    return v;
  };
  auto narrow = [&tolerance](double a, double b) {
    const double scale = std::max(std::abs(a), std::abs(b));
    const double floor = 8 * std::numeric_limits<double>::epsilon() * scale;
    return std::abs(b - a) <= std::max({tolerance.width, tolerance.relative * scale, floor});
  };
  auto genuine = [&](double root) {
    if (tolerance.max_residual == INFINITY) return true;
    const double residual = f(root);
    return std::isfinite(residual) && std::abs(residual) <= tolerance.max_residual;
  };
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
      const double root = 0.5 * (bracket.first + bracket.second);
      if (genuine(root)) roots.push_back(root);
    } catch (const FailedInside&) {
    }
  }
  return roots;
}

}  // namespace hoplab
