// The largest stable apex speed at an energy level over an alpha range (stable_speed.hpp).
#include "hoplab/analysis/stable_speed.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/quantity_rules.hpp"

namespace hoplab {
namespace {

void check(const StableSpeedSpec& spec) {
  if (!std::isfinite(spec.E)) throw InputError("E", "finite", format_number(spec.E));
  auto check_alpha = [](const char* name, double alpha) {
    rules::angle_of_attack().check(name, alpha);
  };
  check_alpha("alpha_min", spec.alpha_min);
  check_alpha("alpha_max", spec.alpha_max);
  if (!(spec.alpha_min < spec.alpha_max))
    throw InputError("alpha_max", "> alpha_min = " + format_number(spec.alpha_min),
                     format_number(spec.alpha_max));
  if (spec.n_alpha < 2 || spec.n_alpha > 100000)
    throw InputError("n_alpha", "in [2, 100000]", std::to_string(spec.n_alpha));
  if (!std::isfinite(spec.y_min) || !std::isfinite(spec.y_max) || !(spec.y_min < spec.y_max))
    throw InputError("y_min, y_max", "finite with y_min < y_max",
                     "[" + format_number(spec.y_min) + ", " + format_number(spec.y_max) + "]");
  if (spec.n_heights < 2 || spec.n_heights > 100000)
    throw InputError("n_heights", "in [2, 100000]", std::to_string(spec.n_heights));
  if (spec.refinements < 0 || spec.refinements > 20)
    throw InputError("refinements", "in [0, 20]", std::to_string(spec.refinements));
  if (spec.k && !(*spec.k > 0 && std::isfinite(*spec.k)))
    throw InputError("k", "> 0 and finite", format_number(*spec.k));
}

struct Scan {
  const StepModel& model;
  StepData& data;
  const StableSpeedSpec& spec;
  const Terrain& terrain;
  double y_top;  // the highest apex scanned: y_max, or the energy's ceiling E / (m g)

  // The fastest stable fixed point at `alpha`, if any.
  std::optional<FixedPoint> at(double alpha) const {
    poll_interrupt();
    StepCommand command;
    command.alpha = alpha;
    command.k = spec.k;
    std::optional<FixedPoint> best;
    for (const FixedPoint& p :
         fixed_points(model, data, command, spec.E, spec.y_min, y_top, spec.n_heights, terrain))
      if (p.stable && (!best || p.vx > best->vx)) best = p;
    return best;
  }
};

void keep_if_faster(StableSpeed& out, double alpha, const std::optional<FixedPoint>& p) {
  if (p && (!out.found || p->vx > out.point.vx)) {
    out.found = true;
    out.alpha = alpha;
    out.point = *p;
  }
}

}  // namespace

StableSpeed largest_stable_speed(const StepModel& model, StepData& data,
                                 const StableSpeedSpec& spec, const Terrain& terrain) {
  check(spec);
  StableSpeed out;
  out.alpha = out.alpha_lowest = out.alpha_highest = NAN;
  const double y_top = std::min(spec.y_max, spec.E / (model.mass() * model.gravity()));
  if (!(y_top > spec.y_min)) return out;  // the energy cannot lift an apex into the scan
  Scan scan{model, data, spec, terrain, y_top};

  const double spacing = (spec.alpha_max - spec.alpha_min) / (spec.n_alpha - 1);
  for (int i = 0; i < spec.n_alpha; ++i) {
    const double alpha = i + 1 == spec.n_alpha ? spec.alpha_max : spec.alpha_min + i * spacing;
    std::optional<FixedPoint> p = scan.at(alpha);
    if (!p) continue;
    ++out.stable_alphas;
    if (std::isnan(out.alpha_lowest)) out.alpha_lowest = alpha;
    out.alpha_highest = alpha;
    keep_if_faster(out, alpha, p);
  }
  if (!out.found) return out;

  // Zoom: rescan the two scan intervals beside the best alpha at an eighth of their spacing.
  double half = spacing;
  for (int round = 0; round < spec.refinements; ++round) {
    const double lo = std::max(spec.alpha_min, out.alpha - half);
    const double hi = std::min(spec.alpha_max, out.alpha + half);
    const double best_before = out.alpha;
    for (int j = 1; j < 8; ++j) {
      const double alpha = lo + (hi - lo) * j / 8;
      if (alpha != best_before) keep_if_faster(out, alpha, scan.at(alpha));
    }
    half = (hi - lo) / 8;
  }
  out.at_edge = out.alpha == spec.alpha_min || out.alpha == spec.alpha_max;
  return out;
}

}  // namespace hoplab
