#include <algorithm>
#include <cmath>

#include "analysis_detail.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {

std::vector<BasinInterval> basin(StepModel& model, const StepCommand& command, double E,
                                 double y_min, double y_max, int n, const Terrain& terrain,
                                 int max_iterations, double edge_tolerance) {
  return basin(model, command, E, fixed_points(model, command, E, y_min, y_max, n, terrain), y_min,
               y_max, n, terrain, max_iterations, edge_tolerance);
}

std::vector<BasinInterval> basin(StepModel& model, const StepCommand& command, double E,
                                 const std::vector<FixedPoint>& all, double y_min, double y_max,
                                 int n, const Terrain& terrain, int max_iterations,
                                 double edge_tolerance) {
  if (max_iterations < 1)
    throw InputError("max_iterations", ">= 1", std::to_string(max_iterations));
  if (!(edge_tolerance > 0) || !std::isfinite(edge_tolerance))
    throw InputError("basin_tolerance", "> 0 and finite (m)", format_number(edge_tolerance));
  std::vector<FixedPoint> stable;
  std::copy_if(all.begin(), all.end(), std::back_inserter(stable),
               [](const FixedPoint& p) { return p.stable; });
  if (stable.empty()) return {};

  // An iterate has returned to a stable fixed point once it is within its capture radius (well
  // inside the gap to any other fixed point) and the next iterate is no farther away.
  std::vector<double> capture(stable.size());
  for (std::size_t j = 0; j < stable.size(); ++j) {
    capture[j] = 1e-3 * model.touchdown_length();
    for (const FixedPoint& other : all)
      if (other.y != stable[j].y)
        capture[j] = std::min(capture[j], 0.25 * std::abs(other.y - stable[j].y));
  }
  auto destination = [&](double y) {
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      ApexMapResult next = analysis_detail::try_apex_map(model, y, E, command, terrain);
      if (!next.ok) return -1;
      for (std::size_t j = 0; j < stable.size(); ++j) {
        double d = std::abs(y - stable[j].y);
        if (d < capture[j] && std::abs(next.y - stable[j].y) <= std::max(d, 1e-9))
          return static_cast<int>(j);
      }
      y = next.y;
    }
    return -1;
  };

  double spacing = (y_max - y_min) / (n - 1);
  std::vector<double> heights(n);
  std::vector<int> label(n);
  for (int i = 0; i < n; ++i) {
    poll_interrupt();
    heights[i] = y_min + spacing * i;
    label[i] = destination(heights[i]);
  }
  // Bisects between a height that returns to j and one that does not.
  auto edge = [&](double inside, double outside, int j) {
    while (std::abs(outside - inside) > edge_tolerance) {
      poll_interrupt();
      double mid = 0.5 * (inside + outside);
      (destination(mid) == j ? inside : outside) = mid;
    }
    return inside;
  };

  std::vector<BasinInterval> out;
  for (std::size_t j = 0; j < stable.size(); ++j) {
    const int jj = static_cast<int>(j);
    BasinInterval b;
    b.fixed_point = stable[j];
    int below = static_cast<int>(std::floor((stable[j].y - y_min) / spacing));
    below = std::clamp(below, 0, n - 2);
    int lo = below, hi = below + 1;
    while (lo >= 0 && label[lo] == jj) --lo;
    while (hi < n && label[hi] == jj) ++hi;
    double inner_lo = lo == below ? stable[j].y : heights[lo + 1];
    double inner_hi = hi == below + 1 ? stable[j].y : heights[hi - 1];
    b.lower = lo < 0 ? y_min : edge(inner_lo, heights[lo], jj);
    b.upper = hi >= n ? y_max : edge(inner_hi, heights[hi], jj);
    b.measure = b.upper - b.lower;
    for (int i = 0; i < n; ++i)
      if (label[i] == jj && (heights[i] < b.lower || heights[i] > b.upper)) b.measure += spacing;
    out.push_back(b);
  }
  return out;
}

}  // namespace hoplab
