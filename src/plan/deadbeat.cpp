#include "hoplab/plan/deadbeat.hpp"

#include <cmath>
#include <memory>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "plan_search.hpp"

namespace hoplab {
namespace {

std::string apex_text(const Apex& apex) {
  return "(y = " + format_number(apex.y) + ", vx = " + format_number(apex.vx) + ")";
}

// The share of each tolerance (and the inverse of the margin's) that a hop ahead may use.
constexpr double kLookaheadShare = 0.75;

void check_alpha(const char* name, double value) {
  rules::angle_of_attack().check(name, value);
}

void check_tolerance(const char* name, double value, double most, const char* unit) {
  require_finite(name, value);
  require_nonnegative(name, value);
  if (!(value <= most))
    throw InputError(name, "<= " + format_number(most) + " " + unit, format_number(value));
}

}  // namespace

DeadbeatPlanner::DeadbeatPlanner(std::shared_ptr<const StepModel> model,
                                 const PlannerOptions& options)
    : model_(std::move(model)), data_(model_->make_data()), options_(options) {
  if (options_.control == PlannerControl::alpha) {
    check_alpha("alpha_min", options_.alpha_min);
    check_alpha("alpha_max", options_.alpha_max);
    if (!(options_.alpha_max > options_.alpha_min))
      throw InputError("alpha_max",
                       "> alpha_min = " + format_number(options_.alpha_min) + " rad (" +
                           format_number(options_.alpha_min * 180 / M_PI) + " deg)",
                       format_number(options_.alpha_max));
  } else {
    require_positive("k_min", options_.k_min);
    require_positive("k_max", options_.k_max);
    if (!(options_.k_max > options_.k_min))
      throw InputError("k_max", "> k_min = " + format_number(options_.k_min),
                       format_number(options_.k_max));
    check_alpha("alpha", options_.alpha);
  }
  if (options_.scan < 4) throw InputError("scan", ">= 4", std::to_string(options_.scan));
  check_tolerance("foothold_margin", options_.foothold_margin, 1.0, "m");
  check_tolerance("y_tolerance", options_.y_tolerance, 1.0, "m");
  check_tolerance("vx_tolerance", options_.vx_tolerance, 10.0, "m/s");
  if (!(options_.lookahead >= 0 && options_.lookahead <= 2))
    throw InputError("lookahead", "0, 1 or 2 (hops)", std::to_string(options_.lookahead));
}

double DeadbeatPlanner::checked_speed(const Apex& apex, const HopTarget& target,
                                      const Terrain& terrain) const {
  check_apex(apex);
  require_finite("target.y", target.y);
  require_finite("target.dE", target.dE);
  const double m = model_->mass(), g = model_->gravity();
  const double E_next = m * g * apex.y + 0.5 * m * apex.vx * apex.vx + target.dE;
  if (m * g * target.y > E_next)
    throw InputError("target.y",
                     "<= (E + dE) / (m g) = " + format_number(E_next / (m * g)) +
                         " m (energy level too low for the height)",
                     format_number(target.y));
  const double clearance = target.y - terrain.height(apex.x);
  if (options_.y_tolerance > 0 && !(options_.y_tolerance < clearance))
    throw InputError(
        "y_tolerance",
        "< the target apex's height above the ground, " + format_number(clearance) + " m",
        format_number(options_.y_tolerance));
  const double vx_target = std::sqrt(std::max(0.0, 2 * (E_next / m - g * target.y)));
  if (options_.vx_tolerance > 0 && !(options_.vx_tolerance < vx_target))
    throw InputError("vx_tolerance", "< the target apex speed " + format_number(vx_target) + " m/s",
                     format_number(options_.vx_tolerance));
  if (options_.foothold_margin > 0 && !terrain.profile())
    throw InputError("foothold_margin",
                     "0 on a terrain without a profile (a function h(x) has no known step edges)",
                     format_number(options_.foothold_margin));
  return vx_target;
}

int DeadbeatPlanner::horizon(const Apex& apex, int ahead, int depth, const Terrain& terrain,
                             const NextTarget& next_target) {
  try {
    const std::optional<HopTarget> next = next_target(ahead, apex);
    if (!next) return depth;  // the run ends before that hop
    const HopTarget& target = *next;
    // The hops ahead start from predicted apexes that the leg misses by a little: they are
    // checked with part of each tolerance held back, and a wider margin.
    PlannerOptions cautious = options_;
    cautious.y_tolerance *= kLookaheadShare;
    cautious.vx_tolerance *= kLookaheadShare;
    cautious.foothold_margin /= kLookaheadShare;
    PlanSearch search(*model_, *data_, cautious, apex, terrain, target,
                      checked_speed(apex, target, terrain));
    std::vector<Probe> scanned;
    const std::vector<Probe> roots = search.roots(target.dE, &scanned);
    int best = 0;
    auto reach = [&](const Probe& p) {
      const int h =
          depth == 1 ? 1 : 1 + horizon(p.next, ahead + 1, depth - 1, terrain, next_target);
      best = std::max(best, h);
      return h == depth;
    };
    for (const Probe& p : roots)
      if (p.safe && reach(p)) return depth;
    search.for_each_trade(roots, scanned, std::nullopt, reach);
    return best;
  } catch (const InputError&) {
    return 0;
  }
}

Plan DeadbeatPlanner::plan(const Apex& apex, const HopTarget& target, const Terrain& terrain,
                           std::optional<double> near, const NextTarget& next_target) {
  PlanSearch search(*model_, *data_, options_, apex, terrain, target,
                    checked_speed(apex, target, terrain));
  std::vector<Probe> scanned;
  const std::vector<Probe> roots = search.roots(target.dE, &scanned);
  if (!search.any_completed(scanned))
    throw InputError("no " + search.range_text() + " completes the hop from apex " +
                     apex_text(apex) + ": " + search.last_failure());
  // The exact plans with a safe foothold, the preferred one (nearest `near`) first, then the
  // trades, least given up first.
  std::vector<Probe> exact;
  for (const Probe& p : roots)
    if (p.safe) exact.push_back(p);
  if (!exact.empty()) std::swap(exact.front(), exact[&choose(exact, near) - exact.data()]);
  const int depth = next_target ? options_.lookahead : 0;
  if (depth == 0 && !exact.empty()) return search.plan_of(exact.front(), false, true);
  // The first plan whose next hops all have plans (without lookahead: the first trade), else
  // the one that reaches furthest (the first of those).
  std::optional<Probe> best;
  bool best_traded = false;
  int best_reach = -1;
  auto consider = [&](const Probe& p, bool traded) {
    const int reach = depth == 0 ? 0 : horizon(p.next, 1, depth, terrain, next_target);
    if (reach > best_reach) best = p, best_traded = traded, best_reach = reach;
    return reach == depth;
  };
  bool done = false;
  for (const Probe& p : exact)
    if ((done = consider(p, false))) break;
  if (!done)
    search.for_each_trade(roots, scanned, near, [&](const Probe& p) { return consider(p, true); });
  if (best) return search.plan_of(*best, best_traded, true);
  if (!options_.closest_when_infeasible) search.throw_infeasible(roots, scanned);
  return search.plan_of(search.closest(scanned), false, false);
}

CommandLaw planned_command_law(DeadbeatPlanner& planner, const CommandSequence& commands,
                               const Terrain& terrain, std::vector<Plan>* plans, int hops) {
  auto previous = std::make_shared<std::optional<double>>();  // the run's last control
  return [&planner, &commands, &terrain, plans, previous, hops](int hop, const Apex& apex) {
    const double m = planner.model().mass(), g = planner.model().gravity();
    const double E = m * g * apex.y + 0.5 * m * apex.vx * apex.vx;
    try {
      const std::optional<double> near =
          planner.options().continuity ? *previous : std::optional<double>();
      auto next_target = [&](int ahead, const Apex& next) -> std::optional<HopTarget> {
        if (hops > 0 && hop + ahead > hops) return std::nullopt;
        return commands.target(hop + ahead, m * g * next.y + 0.5 * m * next.vx * next.vx, m, g);
      };
      Plan plan = planner.plan(apex, commands.target(hop, E, m, g), terrain, near, next_target);
      *previous =
          planner.options().control == PlannerControl::alpha ? plan.command.alpha : *plan.command.k;
      if (plans) plans->push_back(plan);
      return plan.command;
    } catch (const InputError& e) {
      throw CommandFailure(Failure::infeasible, std::string("planner: ") + e.what());
    }
  };
}

nlohmann::json to_json(const PlannerOptions& options) {
  return {{"control", options.control == PlannerControl::alpha ? "alpha" : "k"},
          {"alpha_min", options.alpha_min},
          {"alpha_max", options.alpha_max},
          {"k_min", options.k_min},
          {"k_max", options.k_max},
          {"alpha", options.alpha},
          {"scan", options.scan},
          {"on_infeasible", options.closest_when_infeasible ? "closest" : "error"},
          {"foothold_margin", options.foothold_margin},
          {"y_tolerance", options.y_tolerance},
          {"vx_tolerance", options.vx_tolerance},
          {"lookahead", options.lookahead},
          {"continuity", options.continuity}};
}

}  // namespace hoplab
