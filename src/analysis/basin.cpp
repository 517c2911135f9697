#include <cmath>

#include "basin_search.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {

std::vector<BasinInterval> basin(const StepModel& model, StepData& data, const StepCommand& command,
                                 double E, double y_min, double y_max, int n,
                                 const Terrain& terrain, int max_iterations,
                                 double edge_tolerance) {
  return basin(model, data, command, E,
               fixed_points(model, data, command, E, y_min, y_max, n, terrain), y_min, y_max, n,
               terrain, max_iterations, edge_tolerance);
}

std::vector<BasinInterval> basin(const StepModel& model, StepData& data, const StepCommand& command,
                                 double E, const std::vector<FixedPoint>& all, double y_min,
                                 double y_max, int n, const Terrain& terrain, int max_iterations,
                                 double edge_tolerance) {
  if (max_iterations < 1)
    throw InputError("max_iterations", ">= 1", std::to_string(max_iterations));
  if (!(edge_tolerance >= kMinBasinTolerance) || !std::isfinite(edge_tolerance))
    throw InputError(
        "basin_tolerance",
        ">= 1e-12 and finite (m; heights resolve to about 1e-16 m in double precision)",
        format_number(edge_tolerance));
  using namespace basin_search;
  const Attractors a = attractors(all, model.touchdown_length());
  if (a.stable.empty()) return {};
  const HeightScan scan{y_min, y_max, n};
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    poll_interrupt();
    labels[i] = destination(model, data, command, E, terrain, a, scan.height(i), max_iterations);
  }
  const std::vector<BasinBrackets> bracketed = brackets(a, scan, labels);
  std::vector<double> edges;
  for (const EdgeBracket& bracket : edge_list(bracketed))
    edges.push_back(
        bisect_edge(model, data, command, E, terrain, a, bracket, max_iterations, edge_tolerance));
  return intervals(a, scan, labels, bracketed, edges);
}

}  // namespace hoplab
