#include "hoplab/plan/deadbeat.hpp"

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <limits>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/grid_roots.hpp"

namespace hoplab {
namespace {

std::string apex_text(const Apex& apex) {
  return "(y = " + format_number(apex.y) + ", vx = " + format_number(apex.vx) + ")";
}

}  // namespace

DeadbeatPlanner::DeadbeatPlanner(const StepModel& model, const PlannerOptions& options)
    : model_(model.clone()), options_(options) {
  if (options_.control == PlannerControl::alpha) {
    for (auto [name, value] :
         {std::pair{"alpha_min", options_.alpha_min}, std::pair{"alpha_max", options_.alpha_max}}) {
      require_finite(name, value);
      if (!(std::abs(value) < M_PI / 2))
        throw InputError(name, "in (-pi/2, pi/2)", format_number(value));
    }
    if (!(options_.alpha_max > options_.alpha_min))
      throw InputError("alpha_max", "> alpha_min = " + format_number(options_.alpha_min),
                       format_number(options_.alpha_max));
  } else {
    require_positive("k_min", options_.k_min);
    require_positive("k_max", options_.k_max);
    if (!(options_.k_max > options_.k_min))
      throw InputError("k_max", "> k_min = " + format_number(options_.k_min),
                       format_number(options_.k_max));
    require_finite("alpha", options_.alpha);
    if (!(std::abs(options_.alpha) < M_PI / 2))
      throw InputError("alpha", "in (-pi/2, pi/2)", format_number(options_.alpha));
  }
  if (options_.scan < 4) throw InputError("scan", ">= 4", std::to_string(options_.scan));
}

Plan DeadbeatPlanner::plan(const Apex& apex, const HopTarget& target, const Terrain& terrain) {
  require_finite("apex.x", apex.x);
  require_finite("apex.y", apex.y);
  require_nonnegative("apex.vx", apex.vx);
  require_finite("target.y", target.y);
  require_finite("target.dE", target.dE);
  const double m = model_->mass(), g = model_->gravity();
  const double E_next = m * g * apex.y + 0.5 * m * apex.vx * apex.vx + target.dE;
  if (m * g * target.y > E_next)
    throw InputError("target.y",
                     "<= (E + dE) / (m g) = " + format_number(E_next / (m * g)) +
                         " m (energy level too low for the height)",
                     format_number(target.y));

  const bool by_alpha = options_.control == PlannerControl::alpha;
  auto command_at = [&](double u) {
    StepCommand command;
    command.alpha = by_alpha ? u : options_.alpha;
    if (!by_alpha) command.k = u;
    command.dE = target.dE;
    return command;
  };
  StepResult last_failure;
  auto miss = [&](double u) {
    StepResult r = model_->step(apex, command_at(u), terrain);
    if (!r.ok) {
      last_failure = r;
      return std::numeric_limits<double>::quiet_NaN();
    }
    return r.apex.y - target.y;
  };

  // Scan: alpha linearly, k logarithmically.
  const int n = options_.scan;
  const double lo = by_alpha ? options_.alpha_min : std::log(options_.k_min);
  const double hi = by_alpha ? options_.alpha_max : std::log(options_.k_max);
  auto value_at = [&](double s) { return by_alpha ? s : std::exp(s); };
  std::vector<double> grid(n), misses(n);
  double reach_min = INFINITY, reach_max = -INFINITY;
  for (int i = 0; i < n; ++i) {
    grid[i] = value_at(lo + (hi - lo) * i / (n - 1));
    misses[i] = miss(grid[i]);
    if (std::isfinite(misses[i])) {
      reach_min = std::min(reach_min, misses[i] + target.y);
      reach_max = std::max(reach_max, misses[i] + target.y);
    }
  }
  const std::string control = by_alpha ? "alpha" : "k";
  const std::string range =
      control + " in [" + format_number(value_at(lo)) + ", " + format_number(value_at(hi)) + "]";
  if (!std::isfinite(reach_min))
    throw InputError("no " + range + " completes the hop from apex " + apex_text(apex) + ": " +
                     failure_name(last_failure.failure) + ": " + last_failure.detail);

  // Roots of the miss between grid neighbours, refined with TOMS 748.
  const double width = 1e-13 * std::max(1.0, std::abs(value_at(hi)));
  std::vector<double> roots = grid_roots(miss, grid, misses, width);

  Plan plan;
  double chosen;
  if (!roots.empty()) {
    chosen = roots.front();
    if (previous_)
      for (double root : roots)
        if (std::abs(root - *previous_) < std::abs(chosen - *previous_)) chosen = root;
  } else {
    if (!options_.closest_when_infeasible)
      throw InputError("target.y",
                       "reachable from apex " + apex_text(apex) + " with " + range +
                           " (reachable: " + format_number(reach_min) + " to " +
                           format_number(reach_max) + " m)",
                       format_number(target.y));
    int best = 0;
    for (int i = 1; i < n; ++i)
      if (std::isfinite(misses[i]) &&
          (!std::isfinite(misses[best]) || std::abs(misses[i]) < std::abs(misses[best])))
        best = i;
    double a = grid[std::max(best - 1, 0)], b = grid[std::min(best + 1, n - 1)];
    auto distance = [&](double u) {
      double v = miss(u);
      return std::isfinite(v) ? std::abs(v) : INFINITY;
    };
    boost::uintmax_t iterations = 100;
    chosen = boost::math::tools::brent_find_minima(distance, a, b, 40, iterations).first;
    if (!(distance(chosen) <= std::abs(misses[best]))) chosen = grid[best];
    plan.feasible = false;
  }
  plan.command = command_at(chosen);
  StepResult r = model_->step(apex, plan.command, terrain);
  plan.predicted = r.apex;
  plan.miss = r.apex.y - target.y;
  previous_ = chosen;
  return plan;
}

CommandLaw planned_command_law(DeadbeatPlanner& planner, const CommandSequence& commands,
                               const Terrain& terrain, std::vector<Plan>* plans) {
  return [&planner, &commands, &terrain, plans](int hop, const Apex& apex) {
    const double m = planner.model().mass(), g = planner.model().gravity();
    const double E = m * g * apex.y + 0.5 * m * apex.vx * apex.vx;
    try {
      Plan plan = planner.plan(apex, commands.target(hop, E, m, g), terrain);
      if (plans) plans->push_back(plan);
      return plan.command;
    } catch (const InputError& e) {
      throw CommandFailure(Failure::infeasible, std::string("planner: ") + e.what());
    }
  };
}

}  // namespace hoplab
