#include <algorithm>
#include <cmath>

#include "analysis_detail.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/grid_roots.hpp"

namespace hoplab {
using analysis_detail::try_apex_map;

double map_slope(const StepModel& model, StepData& data, double y, double E,
                 const StepCommand& command, const Terrain& terrain) {
  auto P = [&](double height) {
    ApexMapResult r = try_apex_map(model, data, height, E, command, terrain);
    return r.ok ? r.y : NAN;
  };
  auto central = [&](double h) { return (P(y + h) - P(y - h)) / (2 * h); };
  // Richardson: the h^2 error terms of D(h) and D(h/2) cancel in (4 D(h/2) - D(h)) / 3. The
  // step is large against the integration noise of P (~1e-11 m) and shrinks near failures.
  for (double h = 5e-3 * model.touchdown_length(); h > 1e-6; h /= 4) {
    double slope = (4 * central(h / 2) - central(h)) / 3;
    if (std::isfinite(slope)) return slope;
  }
  return NAN;
}

std::vector<FixedPoint> fixed_points(const StepModel& model, StepData& data,
                                     const StepCommand& command, double E, double y_min,
                                     double y_max, int n, const Terrain& terrain) {
  analysis_detail::check_command(command);
  analysis_detail::check_scan(E, "y_min", y_min, "y_max", y_max, n);
  double y_top = E / (model.mass() * model.gravity());
  if (y_max > y_top)
    throw InputError(
        "y_max",
        "<= E / (m g) = " + format_number(y_top) + " (energy level too low for the height)",
        format_number(y_max));

  std::vector<double> heights(n);
  for (int i = 0; i < n; ++i) heights[i] = y_min + (y_max - y_min) * i / (n - 1);
  auto excess = [&](double y) {
    ApexMapResult r = try_apex_map(model, data, y, E, command, terrain);
    return r.ok ? r.y - y : NAN;
  };
  std::vector<FixedPoint> out;
  RootTolerance tolerance{1e-10};
  tolerance.max_residual = analysis_detail::kMaxApexResidual * std::max(1.0, std::abs(y_max));
  for (double y : grid_roots(excess, heights, tolerance)) {
    FixedPoint p;
    p.y = y;
    p.vx = apex_speed(model, y, E);
    p.slope = map_slope(model, data, y, E, command, terrain);
    p.stable = std::abs(p.slope) < 1;
    out.push_back(p);
  }
  return out;
}

}  // namespace hoplab
