#include "plan_horizon.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// Costs closer than this are equal (the first found is kept): the roots' own precision.
constexpr double kCostTie = 1e-9;
// The bins of apex states met again (m, m/s).
constexpr double kApexBin = 1e-4;

double squared_share(double deviation, double tolerance) {
  return tolerance > 0 ? (deviation / tolerance) * (deviation / tolerance) : 0.0;
}

}  // namespace

HorizonSearch::HorizonSearch(const StepModel& model, StepData& data, const PlannerOptions& options,
                             const PlannerOptions& cautious, const Terrain& terrain,
                             const DeadbeatPlanner::NextTarget& next_target)
    : model_(model),
      data_(data),
      options_(options),
      cautious_(cautious),
      terrain_(terrain),
      next_target_(next_target),
      horizon_(options.horizon) {}

HorizonChoice HorizonSearch::first_hop(const Apex& apex, const HopTarget& target,
                                       std::optional<double> near) {
  best_ = HorizonChoice{};
  seen_.clear();
  expand(apex, target, 0, 0.0, near);
  return best_;
}

SequenceSearch HorizonSearch::any_sequence(const Apex& apex, const HopTarget& target, int hops,
                                           int max_searches) {
  best_ = HorizonChoice{};
  seen_.clear();
  horizon_ = hops;
  any_ = true;
  searches_left_ = max_searches;
  expand(apex, target, 0, 0.0, std::nullopt);
  return {complete() || searches_left_ >= 0, complete(), best_.hops};
}

double HorizonSearch::hop_cost(const Probe& p, const HopTarget& target, double vx_target,
                               const PlannerOptions& options) const {
  const double energy_scale = model_.mass() * model_.gravity() * model_.touchdown_length();
  return squared_share(p.next.y - target.y, options.y_tolerance) +
         squared_share(p.next.vx - vx_target, options.vx_tolerance) +
         kEffortWeight * (p.dE / energy_scale) * (p.dE / energy_scale);
}

void HorizonSearch::record(int hops, double cost) {
  if (hops > best_.hops || (hops == best_.hops && cost < best_.cost - kCostTie)) {
    best_.first = current_first_.probe;
    best_.traded = current_first_.traded;
    best_.cost = cost;
    best_.hops = hops;
  }
}

bool HorizonSearch::seen_cheaper(int index, const Apex& apex, double cost) {
  const auto key =
      std::make_tuple(index, std::llround(apex.x / kApexBin), std::llround(apex.y / kApexBin),
                      std::llround(apex.vx / kApexBin));
  const auto found = seen_.find(key);
  if (found != seen_.end() && found->second <= cost) return true;
  seen_[key] = cost;
  return false;
}

void HorizonSearch::expand(const Apex& apex, const HopTarget& target, int index, double cost,
                           std::optional<double> near) {
  if (index > 0) record(index, cost);
  if (index == horizon_ || (any_ && complete())) return;
  // Looking for any sequence, an apex met again is a dead end already known.
  if (index > 0 && seen_cheaper(index, apex, any_ ? 0.0 : cost)) return;
  if (any_ && --searches_left_ < 0) return;  // the budget is spent: undecided
  const PlannerOptions& options = index == 0 ? options_ : cautious_;
  double vx_target = 0.0;
  try {
    vx_target = target_speed(model_, options_, apex, target, terrain_);
  } catch (const InputError&) {
    return;  // a target this apex cannot aim at: the sequence ends here
  }
  PlanSearch search(model_, data_, options, apex, terrain_, target, vx_target);
  std::vector<Probe> scanned;
  const std::vector<Probe> roots = search.roots(target.dE, &scanned);
  const int levels = options.vx_tolerance > 0 ? kSpeedLevels : 0;
  for (int j = 0; j <= levels; ++j) {
    // Every candidate of speed level j deviates by j / kSpeedLevels of the tolerance in speed.
    const double bound = squared_share(j, kSpeedLevels);
    if (complete() && cost + bound >= best_.cost - kCostTie) return;
    for (int side : j == 0 ? std::vector<int>{0} : std::vector<int>{-1, +1}) {
      for (const Candidate& c :
           candidates(search, roots, scanned, target, side * j, options, near)) {
        if (complete() && cost + c.cost >= best_.cost - kCostTie) continue;
        if (index == 0) current_first_ = c;
        const double total = cost + c.cost;
        std::optional<HopTarget> next = next_target_(index + 1, c.probe.next);
        if (!next) {
          record(horizon_, total);  // the run ends before the next hop
          continue;
        }
        expand(c.probe.next, *next, index + 1, total, c.probe.u);
      }
    }
  }
}

std::vector<HorizonSearch::Candidate> HorizonSearch::candidates(
    PlanSearch& search, const std::vector<Probe>& roots, const std::vector<Probe>& scanned,
    const HopTarget& target, int level, const PlannerOptions& options, std::optional<double> near) {
  std::vector<Candidate> out;
  auto add = [&](const Probe& p, bool traded) {
    out.push_back({p, hop_cost(p, target, search.vx_target(), options), traded});
  };
  if (level == 0) {
    std::vector<Probe> exact;
    for (const Probe& p : roots)
      if (p.safe) exact.push_back(p);
    // The one-hop planner's choice first, so that of equal costs it is kept.
    if (!exact.empty()) std::swap(exact.front(), exact[&choose(exact, near) - exact.data()]);
    for (const Probe& p : exact) add(p, false);
    std::vector<Probe> heights;
    if (options.y_tolerance > 0) search.trade_height(roots, scanned, heights);
    for (const Probe& p : heights) add(p, true);
  } else {
    const double change = options.vx_tolerance * level / kSpeedLevels;
    for (const Probe& p : search.trade_speed(change, near)) add(p, true);
  }
  // Cheapest first; costs within kCostTie keep their order.
  auto key = [](const Candidate& c) { return std::llround(c.cost / kCostTie); };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
  return out;
}

}  // namespace hoplab
