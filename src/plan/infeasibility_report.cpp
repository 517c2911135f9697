#include "infeasibility_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "hoplab/model/foothold.hpp"

namespace hoplab {
namespace {

constexpr double kBlockedResolution = 1e-3;  // m, the sampling of the blocked footholds
constexpr double kMostHeightNeeded = 1.0;    // m, the y_tolerance searched for
constexpr double kSpeedNeededStep = 0.05;    // m/s, the vx_tolerance searched in these steps
constexpr double kMostSpeedNeeded = 1.0;     // m/s, up to this

std::string number_m(double value) {
  return format_number(value) + " m";
}

std::string interval_text(double lo, double hi) {
  return "[" + format_number(lo) + ", " + format_number(hi) + "] m";
}

std::string apex_text(const Apex& apex) {
  return "(y = " + format_number(apex.y) + ", vx = " + format_number(apex.vx) + ")";
}

// The footholds in [lo, hi] closer than `margin` to a step edge (riser_distance, which knows
// every edge kind the terrain has) or than `swing` behind a step up (swing_meets_step), as
// intervals.
std::vector<std::pair<double, double>> blocked_footholds(const Terrain& terrain, double lo,
                                                         double hi, double margin, double swing) {
  std::vector<std::pair<double, double>> out;
  if (!(margin > 0 || swing > 0) || !(hi >= lo)) return out;
  const int n = static_cast<int>(std::ceil((hi - lo) / kBlockedResolution)) + 1;
  bool inside = false;
  for (int i = 0; i < n; ++i) {
    const double x = std::min(hi, lo + i * kBlockedResolution);
    const bool blocked =
        riser_distance(terrain, x, margin) < margin || swing_meets_step(terrain, x, swing);
    if (blocked && !inside) out.push_back({x, x});
    if (blocked) out.back().second = x;
    inside = blocked;
  }
  return out;
}

// The terrain's gaps (Terrain::gaps()) that overlap [lo, hi], as text ("" without any).
std::string gaps_text(const Terrain& terrain, double lo, double hi) {
  std::string out;
  if (const std::vector<GapInterval>* gaps = terrain.gaps())
    for (const GapInterval& g : *gaps)
      if (g.end >= lo && g.begin <= hi)
        out += (out.empty() ? "" : ", ") + interval_text(g.begin, g.end);
  return out;
}

// The least |apex height miss| of a safe control at the hop's energy: the safe control nearest
// each root (any miss), or the closest safe control (refined from the grid).
double height_needed(PlanSearch& search, const std::vector<Probe>& roots,
                     const std::vector<Probe>& scanned) {
  PlannerOptions wide = search.options();
  wide.y_tolerance = kMostHeightNeeded;
  PlanSearch widened(search.model(), search.data(), wide, search.apex(), search.terrain(), search.target(),
                     search.vx_target());
  std::vector<Probe> candidates;
  widened.trade_height(roots, scanned, candidates);
  const Probe closest = search.closest(scanned);
  if (closest.safe) candidates.push_back(closest);
  double best = Infeasibility::kUnknown;
  for (const Probe& p : candidates) {
    const double miss = std::abs(p.next.y - search.target().y);
    if (!(miss >= best)) best = miss;
  }
  return best <= kMostHeightNeeded ? best : Infeasibility::kUnknown;
}

// The least speed change (in steps of kSpeedNeededStep) at which a safe root exists.
double speed_needed(PlanSearch& search) {
  for (double change = kSpeedNeededStep; change <= kMostSpeedNeeded + 1e-9;
       change += kSpeedNeededStep)
    for (int side : {-1, +1}) {
      if (search.vx_target() + side * change <= 0) continue;
      if (!search.trade_speed(side * change, std::nullopt).empty()) return change;
    }
  return Infeasibility::kUnknown;
}

// The gaps of the terrain that the failed controls' feet touched down in or at the edge of
// (edge_contact at a gap's edge, in_gap), as text ("" when none did).
std::string gaps_touched(const Terrain& terrain, const std::vector<Probe>& scanned) {
  const std::vector<GapInterval>* gaps = terrain.gaps();
  if (!gaps) return "";
  constexpr double kAtEdge = 1e-6;  // m
  std::string out;
  for (const GapInterval& g : *gaps) {
    const bool touched = std::any_of(scanned.begin(), scanned.end(), [&](const Probe& p) {
      return (p.failure == Failure::edge_contact || p.failure == Failure::in_gap) &&
             p.foothold_x >= g.begin - kAtEdge && p.foothold_x <= g.end + kAtEdge;
    });
    if (touched) out += (out.empty() ? "" : ", ") + interval_text(g.begin, g.end);
  }
  return out;
}

void explain_reach(PlanSearch& search, const std::vector<Probe>& scanned, Infeasibility& out) {
  // Every control fails; where their feet come down in a gap, the gap is the constraint.
  const std::string gaps = gaps_touched(search.terrain(), scanned);
  if (!gaps.empty()) {
    out.constraint = "foothold";
    out.message = "no plan for the hop (foothold): no " + search.range_text() +
                  " completes the hop from apex " + apex_text(search.apex()) +
                  ": their feet come down in the gaps " + gaps +
                  " (the gaps allow no foothold), e.g. " + search.last_failure();
    return;
  }
  out.constraint = "reach";
  out.message = "no plan for the hop (reach): no " + search.range_text() +
                " completes the hop from apex " + apex_text(search.apex()) + ": " +
                search.last_failure();
}

// The tolerances that would do, and the friction the exact plans need, as message text.
std::string remedies(PlanSearch& search, const std::vector<Probe>& roots,
                     const std::vector<Probe>& scanned, Infeasibility& out) {
  out.y_tolerance_needed = height_needed(search, roots, scanned);
  out.vx_tolerance_needed = speed_needed(search);
  std::string text;
  if (std::isfinite(out.y_tolerance_needed))
    text += "y_tolerance >= " + number_m(out.y_tolerance_needed) + " (given " +
            number_m(search.options().y_tolerance) + ")";
  if (std::isfinite(out.vx_tolerance_needed))
    text += std::string(text.empty() ? "" : " or ") +
            "vx_tolerance >= " + format_number(out.vx_tolerance_needed) + " m/s (given " +
            format_number(search.options().vx_tolerance) + " m/s)";
  text = text.empty() ? "; no y_tolerance up to 1 m nor vx_tolerance up to 1 m/s gives a plan"
                      : "; a plan needs " + text;
  if (search.by_alpha())
    for (const Probe& p : roots)
      if (!(std::tan(std::abs(p.u)) <= out.friction_ratio))
        out.friction_ratio = std::tan(std::abs(p.u));
  if (std::isfinite(out.friction_ratio))
    text += "; the exact plans need a friction coefficient of at least tan(alpha) = " +
            format_number(out.friction_ratio) + " at touchdown";
  return text;
}

// Where the controls that reach the target touch down, as message text.
std::string reaching_footholds(PlanSearch& search, const std::vector<Probe>& roots,
                               const std::vector<Probe>& scanned) {
  if (!roots.empty()) {
    std::string text;
    for (const Probe& p : roots) text += (text.empty() ? "" : ", ") + number_m(p.foothold_x);
    return "the controls that reach it touch down at x = " + text;
  }
  // The roots lie where the steps fail: between two completed controls of opposite miss.
  const double y = search.target().y;
  const Probe* before = nullptr;
  for (const Probe& p : scanned) {
    if (!p.ok) continue;
    if (before && (before->next.y < y) != (p.next.y < y)) {
      const Probe mid = search.probe(0.5 * (before->u + p.u), search.target().dE);
      return "the controls that reach it lie between footholds x = " +
             number_m(before->foothold_x) + " and " + number_m(p.foothold_x) +
             (mid.ok ? "" : ", where the step fails (" + search.last_failure() + ")");
    }
    before = &p;
  }
  return "no control reaches it";
}

}  // namespace

Infeasibility explain_infeasible(PlanSearch& search, const std::vector<Probe>& roots,
                                 const std::vector<Probe>& scanned) {
  Infeasibility out;
  for (const Probe& p : scanned) {
    if (!p.ok) continue;
    out.apex_min = std::isnan(out.apex_min) ? p.next.y : std::min(out.apex_min, p.next.y);
    out.apex_max = std::isnan(out.apex_max) ? p.next.y : std::max(out.apex_max, p.next.y);
    out.foothold_min =
        std::isnan(out.foothold_min) ? p.foothold_x : std::min(out.foothold_min, p.foothold_x);
    out.foothold_max =
        std::isnan(out.foothold_max) ? p.foothold_x : std::max(out.foothold_max, p.foothold_x);
  }
  if (std::isnan(out.apex_min)) {
    explain_reach(search, scanned, out);
    return out;
  }
  const double y = search.target().y, margin = search.options().foothold_margin;
  const std::string reachable = "the apex heights reachable from apex " + apex_text(search.apex()) +
                                " with " + search.range_text() + " are " + number_m(out.apex_min) +
                                " to " + number_m(out.apex_max);
  // The reachable range's end nearest the target, refined from the grid.
  const Probe closest = search.closest(scanned);
  out.apex_min = std::min(out.apex_min, closest.next.y);
  out.apex_max = std::max(out.apex_max, closest.next.y);
  if (y < out.apex_min || y > out.apex_max) {
    out.constraint = "height";
    out.message = "no plan for the hop (height): target.y = " + number_m(y) + " is outside " +
                  reachable + remedies(search, roots, scanned, out);
    return out;
  }
  out.constraint = "foothold";
  const double swing = search.options().swing_clearance;
  out.blocked =
      blocked_footholds(search.terrain(), out.foothold_min, out.foothold_max, margin, swing);
  const std::string gaps = gaps_text(search.terrain(), out.foothold_min, out.foothold_max);
  std::string blocked;
  for (const auto& [lo, hi] : out.blocked)
    blocked += (blocked.empty() ? "" : ", ") + interval_text(lo, hi);
  out.message =
      "no plan for the hop (foothold): target.y = " + number_m(y) + " is within " + reachable +
      ", but " + reaching_footholds(search, roots, scanned) +
      ", none of them at least foothold_margin = " + number_m(margin) + " from every step edge" +
      (swing > 0 ? " and swing_clearance = " + number_m(swing) +
                       " below the swing rule's line over every step up"
                 : "") +
      "; the footholds reachable are x in " + interval_text(out.foothold_min, out.foothold_max) +
      (blocked.empty() ? "" : ", of which the step edges block " + blocked) +
      (gaps.empty() ? "" : " (the gaps " + gaps + " allow no foothold)") +
      remedies(search, roots, scanned, out);
  return out;
}

}  // namespace hoplab
