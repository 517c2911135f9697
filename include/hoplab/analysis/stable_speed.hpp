#pragma once
// The largest stable apex speed at an energy level (paper Fig. 3c): over the angles of attack
// in a range, the stable fixed point of the apex return map with the highest forward speed
// (the lowest apex, since E = m g y + m vx^2 / 2). The alpha scan is refined around its best
// value, so a maximum between scan points (the end of a stable branch, where the slope
// reaches -1 or the fixed point meets the touchdown height) is found to a fraction of the
// spacing; a maximum at either end of the range is flagged, since a wider range may hold a
// faster one.
#include <optional>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

struct StableSpeedSpec {
  double E = 0.0;                           // J
  double alpha_min = 0.0, alpha_max = 0.0;  // rad, in (-pi/2, pi/2), alpha_min < alpha_max
  int n_alpha = 31;                         // scan values, >= 2
  double y_min = 0.0, y_max = 0.0;          // apex heights scanned per alpha (clipped to E/(m g))
  int n_heights = 100;                      // >= 2
  int refinements = 3;                      // zoom rounds around the best alpha, >= 0
  std::optional<double> k;                  // N/m; the model's when unset
};

struct StableSpeed {
  bool found = false;         // a stable fixed point at some scanned alpha
  double alpha = 0.0;         // rad, where the fastest one is (NaN when !found)
  FixedPoint point;           // y, vx, slope of it
  bool at_edge = false;       // alpha is alpha_min or alpha_max
  int stable_alphas = 0;      // scan values (before refinement) with a stable fixed point
  double alpha_lowest = 0.0;  // rad, the lowest and highest of them (NaN when none)
  double alpha_highest = 0.0;
};

// Polls poll_interrupt() once per alpha. InputError for a bad range, height scan, E or k.
StableSpeed largest_stable_speed(const StepModel& model, StepData& data,
                                 const StableSpeedSpec& spec, const Terrain& terrain);

}  // namespace hoplab
