#include "plan_search.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <limits>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/grid_roots.hpp"
#include "hoplab/model/foothold.hpp"
#include "infeasibility_report.hpp"

namespace hoplab {
namespace {

// Bisection of a safe foothold's edge, to 1e-7 of the grid step.
constexpr int kBoundaryIterations = 24;
// Bisection of a gap's edge, to 1e-3 of the grid step: enough to bracket a root beside the gap.
constexpr int kGapIterations = 10;
constexpr int kGapDepth = 2;  // finer looks into a bracket with a gap inside
constexpr int kGapSubdivision = 8;
// The foot's flight must pass every step edge at least this share of the foothold margin away:
// a foot that grazes an edge in the model clips it in the simulation (its sphere, and the
// model's small error on the path).
constexpr double kPathShare = 0.5;
// A speed trade keeps this part of the impact loss as pre-compression: the simulated leg's
// measured loss differs a little from SLIPic's, and it refuses a dE below -loss.
constexpr double kLossHeadroom = 0.05;

}  // namespace

const Probe& choose(const std::vector<Probe>& candidates, std::optional<double> near) {
  const Probe* best = &candidates.front();
  if (near)
    for (const Probe& p : candidates)
      if (std::abs(p.u - *near) < std::abs(best->u - *near)) best = &p;
  return *best;
}

double target_speed(const StepModel& model, const PlannerOptions& options, const Apex& apex,
                    const HopTarget& target, const Terrain& terrain) {
  check_apex(apex);
  require_finite("target.y", target.y);
  require_finite("target.dE", target.dE);
  const double m = model.mass(), g = model.gravity();
  const double E_next = m * g * apex.y + 0.5 * m * apex.vx * apex.vx + target.dE;
  if (m * g * target.y > E_next)
    throw InputError("target.y",
                     "<= (E + dE) / (m g) = " + format_number(E_next / (m * g)) +
                         " m (energy level too low for the height)",
                     format_number(target.y));
  const double clearance = target.y - terrain.height(apex.x);
  if (options.y_tolerance > 0 && !(options.y_tolerance < clearance))
    throw InputError(
        "y_tolerance",
        "< the target apex's height above the ground, " + format_number(clearance) + " m",
        format_number(options.y_tolerance));
  const double vx_target = std::sqrt(std::max(0.0, 2 * (E_next / m - g * target.y)));
  if (options.vx_tolerance > 0 && !(options.vx_tolerance < vx_target))
    throw InputError("vx_tolerance", "< the target apex speed " + format_number(vx_target) + " m/s",
                     format_number(options.vx_tolerance));
  if (options.foothold_margin > 0 && !terrain.profile())
    throw InputError("foothold_margin",
                     "0 on a terrain without a profile (a function h(x) has no known step edges)",
                     format_number(options.foothold_margin));
  if (options.swing_clearance > 0 && !terrain.profile())
    throw InputError("swing_clearance",
                     "0 on a terrain without a profile (a function h(x) has no known step edges)",
                     format_number(options.swing_clearance));
  return vx_target;
}

PlannerOptions cautious_options(const PlannerOptions& options) {
  PlannerOptions cautious = options;
  cautious.y_tolerance *= kLookaheadShare;
  cautious.vx_tolerance *= kLookaheadShare;
  cautious.foothold_margin /= kLookaheadShare;
  return cautious;
}

PlanSearch::PlanSearch(const StepModel& model, StepData& data, const PlannerOptions& options,
                       const Apex& apex, const Terrain& terrain, const HopTarget& target,
                       double vx_target)
    : model_(model),
      data_(data),
      options_(options),
      apex_(apex),
      terrain_(terrain),
      target_(target),
      vx_target_(vx_target),
      by_alpha_(options.control == PlannerControl::alpha) {
  // Alpha linearly, k logarithmically.
  const int n = options.scan;
  const double lo = by_alpha_ ? options.alpha_min : std::log(options.k_min);
  const double hi = by_alpha_ ? options.alpha_max : std::log(options.k_max);
  for (int i = 0; i < n; ++i) {
    const double s = lo + (hi - lo) * i / (n - 1);
    grid_.push_back(by_alpha_ ? s : std::exp(s));
  }
}

StepCommand PlanSearch::command_at(double u, double dE) const {
  StepCommand command;
  command.alpha = by_alpha_ ? u : options_.alpha;
  if (!by_alpha_) command.k = u;
  command.dE = dE;
  return command;
}

Probe PlanSearch::probe(double u, double dE) {
  Probe p;
  p.u = u;
  p.dE = dE;
  StepResult r;
  try {
    r = model_.step(data_, apex_, command_at(u, dE), terrain_);
  } catch (const InputError& e) {
    last_failure_ = e.what();  // this control cannot take the command: skip it
    return p;
  }
  if (!r.ok) {
    last_failure_ = std::string(failure_name(r.failure)) + ": " + r.detail;
    p.failure = r.failure;
    p.foothold_x = r.touchdown.foot_x;
    return p;
  }
  p.ok = true;
  p.next = r.apex;
  p.loss = r.loss;
  p.foothold_x = r.touchdown.foot_x;
  const double margin = options_.foothold_margin + height_error_shift(r.touchdown);
  p.safe = (!(margin > 0) || foothold_clear(terrain_, apex_, r.touchdown, model_.gravity(), margin,
                                            kPathShare * margin)) &&
           !swing_meets_step(terrain_, p.foothold_x, options_.swing_clearance);
  return p;
}

double PlanSearch::height_error_shift(const EventState& touchdown) const {
  // A ground dh higher meets the descending foot dh / |vy / vx| earlier (SLIPic's foot moves
  // with the CoG in flight).
  const double dh = options_.noise_margin * options_.terrain_noise;
  return dh > 0 ? dh * std::abs(touchdown.vx / touchdown.vy) : 0.0;
}

double PlanSearch::miss(const Probe& p) const {
  return p.ok ? p.next.y - target_.y : std::numeric_limits<double>::quiet_NaN();
}

std::vector<Probe> PlanSearch::roots(double dE, std::vector<Probe>* scanned) {
  std::vector<Probe> grid_probes;
  for (double u : grid_) grid_probes.push_back(probe(u, dE));
  std::vector<Probe> out;
  roots_between(grid_probes, dE, kGapDepth, out);
  if (scanned) *scanned = std::move(grid_probes);
  return out;
}

void PlanSearch::roots_between(const std::vector<Probe>& points, double dE, int depth,
                               std::vector<Probe>& out) {
  // The grid with the edges of every gap of failed controls (a foot on a riser's face, say)
  // added: a root between a grid point and a gap is bracketed by the gap's edge.
  std::vector<Probe> refined;
  for (std::size_t i = 0; i < points.size(); ++i) {
    refined.push_back(points[i]);
    if (i + 1 < points.size() && points[i].ok != points[i + 1].ok)
      refined.push_back(gap_edge(points[i], points[i + 1], dE));
  }
  std::vector<double> grid, misses;
  for (const Probe& p : refined) grid.push_back(p.u), misses.push_back(miss(p));
  auto f = [&](double u) { return miss(probe(u, dE)); };
  const double width = 1e-13 * std::max(1.0, std::abs(grid_.back()));
  for (std::size_t i = 0; i + 1 < refined.size(); ++i) {
    const std::vector<double> pair_grid{grid[i], grid[i + 1]}, pair{misses[i], misses[i + 1]};
    const std::vector<double> found = grid_roots(f, pair_grid, pair, width);
    const bool sign_change = std::isfinite(pair[0]) && std::isfinite(pair[1]) &&
                             (pair[0] < 0) != (pair[1] < 0) && pair[0] != 0 && pair[1] != 0;
    if (sign_change && found.empty() && depth > 0) {
      // A gap inside the bracket: look again on a finer grid.
      std::vector<Probe> finer;
      for (int j = 0; j <= kGapSubdivision; ++j)
        finer.push_back(probe(grid[i] + (grid[i + 1] - grid[i]) * j / kGapSubdivision, dE));
      roots_between(finer, dE, depth - 1, out);
      continue;
    }
    for (double u : found) {
      if (!out.empty() && std::abs(out.back().u - u) <= width) continue;  // a root at a point
      Probe p = probe(u, dE);
      if (p.ok) out.push_back(p);
    }
  }
}

Probe PlanSearch::gap_edge(const Probe& a, const Probe& b, double dE) {
  Probe ok = a.ok ? a : b;
  double failed = a.ok ? b.u : a.u;
  for (int it = 0; it < kGapIterations; ++it) {
    const Probe mid = probe(0.5 * (ok.u + failed), dE);
    if (mid.ok)
      ok = mid;
    else
      failed = mid.u;
  }
  return ok;
}

bool PlanSearch::any_completed(const std::vector<Probe>& probes) const {
  for (const Probe& p : probes)
    if (p.ok) return true;
  return false;
}

void PlanSearch::for_each_trade(const std::vector<Probe>& roots, const std::vector<Probe>& scanned,
                                std::optional<double> near,
                                const std::function<bool(const Probe&)>& visit) {
  std::vector<Probe> heights;
  if (options_.y_tolerance > 0) trade_height(roots, scanned, heights);
  std::stable_sort(heights.begin(), heights.end(),
                   [this](const Probe& a, const Probe& b) { return cost(a) < cost(b); });
  std::size_t next_height = 0;
  // Height trades up to a cost, then the speed trades of that cost (a share of vx_tolerance).
  auto visit_heights_up_to = [&](double most) {
    for (; next_height < heights.size() && cost(heights[next_height]) <= most; ++next_height)
      if (visit(heights[next_height])) return true;
    return false;
  };
  if (options_.vx_tolerance > 0)
    for (int level = 1; level <= kSpeedLevels; ++level) {
      if (visit_heights_up_to(static_cast<double>(level) / kSpeedLevels)) return;
      for (int side : {-1, +1})
        for (const Probe& p :
             trade_speed(side * options_.vx_tolerance * level / kSpeedLevels, near))
          if (visit(p)) return;
    }
  visit_heights_up_to(INFINITY);
}

double PlanSearch::cost(const Probe& p) const {
  return std::abs(miss(p)) / options_.y_tolerance;  // of a height trade
}

void PlanSearch::trade_height(const std::vector<Probe>& roots, const std::vector<Probe>& scanned,
                              std::vector<Probe>& out) {
  for (const Probe& root : roots) {
    // Walk the grid away from the root to the first safe control, then bisect the foothold's
    // edge between the root (unsafe) and it: the safe control nearest the root.
    for (int side : {-1, +1}) {
      const Probe* safe = nullptr;
      for (std::size_t k = 0; k < scanned.size() && !safe; ++k) {
        const Probe& p = scanned[side > 0 ? k : scanned.size() - 1 - k];
        if ((side > 0 ? p.u > root.u : p.u < root.u) && p.safe) safe = &p;
      }
      if (!safe) continue;
      double unsafe_u = root.u;
      Probe edge = *safe;
      for (int it = 0; it < kBoundaryIterations; ++it) {
        const Probe mid = probe(0.5 * (unsafe_u + edge.u), target_.dE);
        if (mid.safe)
          edge = mid;
        else
          unsafe_u = mid.u;
      }
      if (std::abs(miss(edge)) <= options_.y_tolerance) out.push_back(edge);
    }
  }
}

std::vector<Probe> PlanSearch::trade_speed(double change, std::optional<double> near) {
  // At the target height, an apex speed vx needs the energy change dE + m (vx^2 - vx_t^2) / 2.
  const double vx = vx_target_ + change;
  const double dE = target_.dE + 0.5 * model_.mass() * (vx * vx - vx_target_ * vx_target_);
  std::vector<Probe> safe;
  for (const Probe& p : roots(dE))
    if (p.safe && p.loss + p.dE >= kLossHeadroom * p.loss) safe.push_back(p);
  if (!safe.empty()) std::swap(safe.front(), safe[&choose(safe, near) - safe.data()]);
  return safe;
}

Probe PlanSearch::closest(const std::vector<Probe>& scanned) {
  bool any_safe = false;
  for (const Probe& p : scanned) any_safe = any_safe || p.safe;
  auto counts = [&](const Probe& p) { return any_safe ? p.safe : p.ok; };
  int best = -1;
  for (int i = 0; i < static_cast<int>(scanned.size()); ++i)
    if (counts(scanned[i]) &&
        (best < 0 || std::abs(miss(scanned[i])) < std::abs(miss(scanned[best]))))
      best = i;
  const int n = static_cast<int>(scanned.size());
  const double a = scanned[std::max(best - 1, 0)].u, b = scanned[std::min(best + 1, n - 1)].u;
  auto distance = [&](double u) {
    const Probe p = probe(u, target_.dE);
    return counts(p) ? std::abs(miss(p)) : INFINITY;
  };
  boost::uintmax_t iterations = 100;
  const double u = boost::math::tools::brent_find_minima(distance, a, b, 40, iterations).first;
  const Probe refined = probe(u, target_.dE);
  if (counts(refined) && std::abs(miss(refined)) <= std::abs(miss(scanned[best]))) return refined;
  return scanned[best];
}

std::string PlanSearch::range_text() const {
  if (by_alpha_) return "alpha in " + format_angle_range(grid_.front(), grid_.back());
  return "k in [" + format_number(grid_.front()) + ", " + format_number(grid_.back()) + "] N/m";
}

void PlanSearch::throw_infeasible(const std::vector<Probe>& roots,
                                  const std::vector<Probe>& scanned) {
  throw InfeasibleHop(explain_infeasible(*this, roots, scanned));
}

Plan PlanSearch::plan_of(const Probe& p, bool adjusted, bool feasible) const {
  Plan plan;
  plan.command = command_at(p.u, p.dE);
  plan.predicted = p.next;
  plan.feasible = feasible;
  plan.adjusted = adjusted;
  plan.miss = miss(p);
  plan.foothold_x = p.foothold_x;
  plan.edge_distance = riser_distance(terrain_, p.foothold_x, 1.0);
  return plan;
}

}  // namespace hoplab
