#include "hoplab/plan/deadbeat.hpp"

#include <cmath>
#include <memory>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "plan_horizon.hpp"
#include "plan_search.hpp"
#include "terrain_knowledge.hpp"

namespace hoplab {
namespace {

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
  check_tolerance("swing_clearance", options_.swing_clearance, 1.0, "m");
  check_tolerance("y_tolerance", options_.y_tolerance, 1.0, "m");
  check_tolerance("vx_tolerance", options_.vx_tolerance, 10.0, "m/s");
  if (!(options_.lookahead >= 0 && options_.lookahead <= 2))
    throw InputError("lookahead", "0, 1 or 2 (hops)", std::to_string(options_.lookahead));
  if (!(options_.horizon >= 1 && options_.horizon <= kMaxHorizon))
    throw InputError("horizon",
                     "a whole number from 1 to " + std::to_string(kMaxHorizon) + " (hops)",
                     std::to_string(options_.horizon));
  if (!(options_.sensing_horizon > 0))
    throw InputError("sensing_horizon", "> 0 m (none: the whole terrain)",
                     format_number(options_.sensing_horizon));
  check_tolerance("terrain_noise", options_.terrain_noise, 1.0, "m");
  check_tolerance("noise_margin", options_.noise_margin, 10.0, "(standard deviations)");
  if (options_.horizon > 1 && options_.lookahead > 0)
    throw InputError("lookahead", "0 with horizon > 1 (the horizon plans the hops ahead itself)",
                     std::to_string(options_.lookahead));
}

int DeadbeatPlanner::reach_ahead(const Apex& apex, int ahead, int depth, const Terrain& terrain,
                                 const NextTarget& next_target) {
  try {
    const std::optional<HopTarget> next = next_target(ahead, apex);
    if (!next) return depth;  // the run ends before that hop
    const HopTarget& target = *next;
    const PlannerOptions cautious = cautious_options(options_);
    PlanSearch search(*model_, *data_, cautious, apex, terrain, target,
                      target_speed(*model_, options_, apex, target, terrain));
    std::vector<Probe> scanned;
    const std::vector<Probe> roots = search.roots(target.dE, &scanned);
    int best = 0;
    auto reach = [&](const Probe& p) {
      const int h =
          depth == 1 ? 1 : 1 + reach_ahead(p.next, ahead + 1, depth - 1, terrain, next_target);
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
  if (knowledge_is_partial(options_)) {
    const GappedTerrain map = known_map(terrain, options_, apex.x);
    if (options_.noise_margin > 0 && options_.terrain_noise > 0)
      return plan_robust(apex, target, map, near, next_target);
    return plan_known(apex, target, map, near, next_target);
  }
  return plan_known(apex, target, terrain, near, next_target);
}

Plan DeadbeatPlanner::plan_robust(const Apex& apex, const HopTarget& target, const Terrain& map,
                                  std::optional<double> near, const NextTarget& next_target) {
  // The footholds clear of the map's error first; without one, the plain margin's plan (a
  // foothold that may be off is better than none).
  const PlannerOptions given = options_;
  auto attempt = [&](const PlannerOptions& options) {
    options_ = options;
    try {
      Plan plan = plan_known(apex, target, map, near, next_target);
      options_ = given;
      return plan;
    } catch (...) {
      options_ = given;
      throw;
    }
  };
  PlannerOptions robust = given;
  robust.closest_when_infeasible = false;
  try {
    return attempt(robust);
  } catch (const InfeasibleHop&) {
  }
  PlannerOptions plain = given;
  plain.noise_margin = 0;
  return attempt(plain);
}

Plan DeadbeatPlanner::plan_known(const Apex& apex, const HopTarget& target, const Terrain& terrain,
                                 std::optional<double> near, const NextTarget& next_target) {
  if (options_.horizon > 1) {
    std::optional<Plan> plan = plan_horizon(apex, target, terrain, near, next_target);
    if (plan) return *plan;
    // The first hop has no candidate: the one-hop planner, which has none either, says why (or
    // gives the closest plan).
  }
  return plan_one_hop(apex, target, terrain, near, next_target);
}

std::optional<Plan> DeadbeatPlanner::plan_horizon(const Apex& apex, const HopTarget& target,
                                                  const Terrain& terrain,
                                                  std::optional<double> near,
                                                  const NextTarget& next_target) {
  const double vx_target = target_speed(*model_, options_, apex, target, terrain);
  const NextTarget ahead = targets_ahead(apex, target, terrain, next_target);
  const PlannerOptions cautious = cautious_options(options_);
  HorizonChoice choice = HorizonSearch(*model_, *data_, options_, cautious, terrain, ahead)
                             .first_hop(apex, target, near);
  if (choice.first && choice.hops < options_.horizon) {
    // Every sequence dead-ends with the hops ahead held to the cautious share: allow them the
    // full tolerances and margin rather than walk into the dead end.
    const HorizonChoice bolder = HorizonSearch(*model_, *data_, options_, options_, terrain, ahead)
                                     .first_hop(apex, target, near);
    if (bolder.hops > choice.hops) choice = bolder;
  }
  if (!choice.first) return std::nullopt;
  Plan plan = PlanSearch(*model_, *data_, options_, apex, terrain, target, vx_target)
                  .plan_of(*choice.first, choice.traded, true);
  plan.horizon_cost = choice.cost;
  plan.horizon_hops = choice.hops;
  return plan;
}

DeadbeatPlanner::NextTarget DeadbeatPlanner::targets_ahead(const Apex& apex,
                                                           const HopTarget& target,
                                                           const Terrain& terrain,
                                                           const NextTarget& next_target) const {
  if (next_target) return next_target;
  // A single plan (no run): the hops ahead hold the apex the target aims at.
  const double vx_target = target_speed(*model_, options_, apex, target, terrain);
  const double m = model_->mass(), g = model_->gravity();
  const double E_goal = m * g * target.y + 0.5 * m * vx_target * vx_target;
  const double y = target.y;
  return [m, g, E_goal, y](int, const Apex& a) -> std::optional<HopTarget> {
    return HopTarget{y, E_goal - (m * g * a.y + 0.5 * m * a.vx * a.vx)};
  };
}

DeadbeatPlanner::Crossing DeadbeatPlanner::crossing(const Apex& apex, const HopTarget& target,
                                                    const Terrain& terrain, int hops,
                                                    const NextTarget& next_target,
                                                    int max_searches) {
  if (!(hops >= 1)) throw InputError("hops", ">= 1", std::to_string(hops));
  // Empty: the targets of a run with no commands (planned_command_law with the start apex held):
  // every hop after the first at the height `target.y` with no energy change, so that a speed
  // traded on one hop is the next hop's target speed, as in the run.
  const double y = target.y;
  const NextTarget run_targets = [y](int, const Apex&) { return HopTarget{y, 0.0}; };
  HorizonSearch search(*model_, *data_, options_, options_, terrain,
                       next_target ? next_target : run_targets);
  const SequenceSearch found = search.any_sequence(apex, target, hops, max_searches);
  return {found.decided, found.exists, found.hops};
}

Plan DeadbeatPlanner::plan_one_hop(const Apex& apex, const HopTarget& target,
                                   const Terrain& terrain, std::optional<double> near,
                                   const NextTarget& next_target) {
  PlanSearch search(*model_, *data_, options_, apex, terrain, target,
                    target_speed(*model_, options_, apex, target, terrain));
  std::vector<Probe> scanned;
  const std::vector<Probe> roots = search.roots(target.dE, &scanned);
  if (!search.any_completed(scanned)) search.throw_infeasible(roots, scanned);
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
    const int reach = depth == 0 ? 0 : reach_ahead(p.next, 1, depth, terrain, next_target);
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
                               const Terrain& terrain, std::vector<Plan>* plans, int hops,
                               Infeasibility* infeasible) {
  auto previous = std::make_shared<std::optional<double>>();  // the run's last control
  return [&planner, &commands, &terrain, plans, previous, hops, infeasible](int hop,
                                                                            const Apex& apex) {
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
    } catch (const InfeasibleHop& e) {
      if (infeasible) *infeasible = e.infeasibility();
      throw CommandFailure(Failure::infeasible, std::string("planner: ") + e.what());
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
          {"swing_clearance", options.swing_clearance},
          {"y_tolerance", options.y_tolerance},
          {"vx_tolerance", options.vx_tolerance},
          {"lookahead", options.lookahead},
          {"horizon", options.horizon},
          {"sensing_horizon", std::isfinite(options.sensing_horizon)
                                  ? nlohmann::json(options.sensing_horizon)
                                  : nlohmann::json(nullptr)},
          {"terrain_noise", options.terrain_noise},
          {"noise_seed", options.noise_seed},
          {"noise_margin", options.noise_margin},
          {"continuity", options.continuity}};
}

}  // namespace hoplab
