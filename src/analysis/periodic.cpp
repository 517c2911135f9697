#include <algorithm>
#include <cmath>

#include "analysis_detail.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/grid_roots.hpp"

namespace hoplab {
namespace {

constexpr int kScanPerDecade = 10;  // periodic_k: stiffness values scanned per decade at least

// Roots over `grid` of P(y) - y, where the command at each value comes from `command_at`.
// Every root is checked by a step from it: a sign change across a jump of the map (a change of
// failure mode, a different foothold) is no periodic solution.
std::vector<PeriodicSolution> periodic_roots(const StepModel& model, StepData& data,
                                             const Apex& apex, const Terrain& terrain,
                                             const std::vector<double>& grid,
                                             RootTolerance tolerance,
                                             const std::function<StepCommand(double)>& command_at) {
  require_finite("y", apex.y);
  require_nonnegative("vx", apex.vx);
  double E = model.mass() * (model.gravity() * apex.y + 0.5 * apex.vx * apex.vx);
  int below_touchdown = 0;
  auto excess = [&](double value) {
    ApexMapResult r =
        analysis_detail::try_apex_map(model, data, apex.y, E, command_at(value), terrain);
    below_touchdown += r.failure == Failure::apex_below_touchdown;
    return r.ok ? r.y - apex.y : NAN;
  };
  tolerance.max_residual = analysis_detail::kMaxApexResidual * std::max(1.0, std::abs(apex.y));
  std::vector<double> roots = grid_roots(excess, grid, tolerance);
  if (below_touchdown >= static_cast<int>(grid.size()))
    throw InputError("y", "above the touchdown height (leg placed at alpha)",
                     format_number(apex.y));
  std::vector<PeriodicSolution> out;
  for (double value : roots) {
    PeriodicSolution s;
    s.value = value;
    s.slope = map_slope(model, data, apex.y, E, command_at(value), terrain);
    s.stable = std::abs(s.slope) < 1;
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::vector<PeriodicSolution> periodic_alpha(const StepModel& model, StepData& data,
                                             const Apex& apex, double alpha_min, double alpha_max,
                                             const Terrain& terrain, int n,
                                             const StepCommand& base) {
  analysis_detail::check_scan(0.0, "alpha_min", alpha_min, "alpha_max", alpha_max, n);
  StepCommand probe = base;
  for (double alpha : {alpha_min, alpha_max}) {
    probe.alpha = alpha;
    analysis_detail::check_command(probe);
  }
  std::vector<double> grid(n);
  for (int i = 0; i < n; ++i) grid[i] = alpha_min + (alpha_max - alpha_min) * i / (n - 1);
  return periodic_roots(model, data, apex, terrain, grid, RootTolerance{1e-13}, [&](double alpha) {
    StepCommand c = base;
    c.alpha = alpha;
    return c;
  });
}

std::vector<PeriodicSolution> periodic_k(const StepModel& model, StepData& data, const Apex& apex,
                                         double alpha, double k_min, double k_max,
                                         const Terrain& terrain, int n) {
  analysis_detail::check_scan(0.0, "k_min", k_min, "k_max", k_max, n);
  require_positive("k_min", k_min);
  StepCommand base;
  base.alpha = alpha;
  analysis_detail::check_command(base);
  // Log-spaced, with at least kScanPerDecade values per decade: 64 values over 300 decades step
  // past a root next to a failing stiffness. Brackets are refined relative to k (an absolute
  // width of 1e-12 k_max stopped at once for k_max = 9.2e18 and returned a non-root).
  const double decades = std::log10(k_max) - std::log10(k_min);
  const int scan = std::max(n, static_cast<int>(std::ceil(decades * kScanPerDecade)) + 1);
  std::vector<double> grid(scan);
  for (int i = 0; i < scan; ++i)
    grid[i] = std::pow(10.0, std::log10(k_min) + decades * i / (scan - 1));
  grid.back() = k_max;
  return periodic_roots(model, data, apex, terrain, grid, RootTolerance{0, 1e-12}, [&](double k) {
    StepCommand c = base;
    c.k = k;
    return c;
  });
}

}  // namespace hoplab
