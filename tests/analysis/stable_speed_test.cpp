// The largest stable apex speed over an alpha range (analysis/stable_speed.hpp) against a fine
// brute-force scan of fixed points made here, the edge flag, models without a stable point,
// and bad input.
#include "hoplab/analysis/stable_speed.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;
const FlatTerrain ground(0);

HybridModel backward_slipic() {
  SlipicParams p;
  p.leg.knee = Knee::backward;
  return slipic_model(p);
}

StableSpeedSpec spec_at(double E, double alpha_min, double alpha_max, int n_alpha) {
  StableSpeedSpec spec;
  spec.E = E;
  spec.alpha_min = alpha_min;
  spec.alpha_max = alpha_max;
  spec.n_alpha = n_alpha;
  spec.y_min = 0.2;
  spec.y_max = 1.0;
  spec.n_heights = 60;
  return spec;
}

// The fastest stable fixed point over alpha in [lo, hi] at `step`, by direct fixed-point scans.
double brute_force(const StepModel& model, const StableSpeedSpec& spec, double lo, double hi,
                   double step) {
  double best = -INFINITY;
  const std::unique_ptr<StepData> data = model.make_data();
  const double y_top = std::min(spec.y_max, spec.E / (model.mass() * model.gravity()));
  for (double alpha = lo; alpha <= hi + 1e-12; alpha += step) {
    StepCommand command;
    command.alpha = alpha;
    for (const FixedPoint& p :
         fixed_points(model, *data, command, spec.E, spec.y_min, y_top, spec.n_heights, ground))
      if (p.stable) best = std::max(best, p.vx);
  }
  return best;
}

TEST(StableSpeed, TheRefinedScanFindsTheFineScansMaximum) {
  // Backward knee at 35 J: the stable branch ends near alpha = -10 deg, between scan points of
  // a 1.2 deg coarse scan; three refinements resolve it to 0.02 deg.
  HybridModel model = backward_slipic();
  const std::unique_ptr<StepData> data = model.make_data();
  const StableSpeedSpec spec = spec_at(35, -12 * deg, 0, 11);
  const StableSpeed s = largest_stable_speed(model, *data, spec, ground);
  ASSERT_TRUE(s.found);
  EXPECT_FALSE(s.at_edge);
  const double fine = brute_force(model, spec, -12 * deg, 0, 0.05 * deg);
  EXPECT_NEAR(s.point.vx, fine, 5e-4);
  // The result is a stable fixed point of the map at its alpha and energy.
  StepCommand command;
  command.alpha = s.alpha;
  ApexMapResult next = apex_map(model, *data, s.point.y, 35, command, ground);
  ASSERT_TRUE(next.ok);
  EXPECT_NEAR(next.y, s.point.y, 1e-8);
  EXPECT_LT(std::abs(s.point.slope), 1);
  EXPECT_NEAR(0.5 * model.mass() * s.point.vx * s.point.vx + model.mass() * 9.81 * s.point.y, 35,
              1e-9);
}

TEST(StableSpeed, WithoutRefinementItIsTheCoarseScansBest) {
  HybridModel model = backward_slipic();
  const std::unique_ptr<StepData> data = model.make_data();
  StableSpeedSpec spec = spec_at(35, -12 * deg, 0, 7);
  spec.refinements = 0;
  const StableSpeed s = largest_stable_speed(model, *data, spec, ground);
  EXPECT_NEAR(s.point.vx, brute_force(model, spec, -12 * deg, 0, 2 * deg), 1e-12);
}

TEST(StableSpeed, AMaximumAtTheEndOfTheRangeIsFlagged) {
  // Over 0..10 deg the speed of the stable points rises as alpha falls: the best is alpha = 0.
  HybridModel model = backward_slipic();
  const std::unique_ptr<StepData> data = model.make_data();
  const StableSpeed s = largest_stable_speed(model, *data, spec_at(35, 0, 10 * deg, 11), ground);
  ASSERT_TRUE(s.found);
  EXPECT_TRUE(s.at_edge);
  EXPECT_EQ(s.alpha, 0);
  const StableSpeedSpec spec = spec_at(35, 0, 10 * deg, 11);
  EXPECT_NEAR(s.point.vx, brute_force(model, spec, 0, 0, 1), 1e-12);
  // The scan values with a stable point, counted here.
  int stable = 0;
  double highest = NAN;
  for (int i = 0; i <= 10; ++i)
    if (std::isfinite(brute_force(model, spec, i * deg, i * deg, 1))) {
      ++stable;
      highest = i * deg;
    }
  EXPECT_EQ(s.stable_alphas, stable);
  EXPECT_EQ(s.alpha_lowest, 0);
  EXPECT_NEAR(s.alpha_highest, highest, 1e-15);
}

TEST(StableSpeed, SlipHasNoStablePointAt25J) {
  HybridModel slip = slip_model();
  const std::unique_ptr<StepData> slip_data = slip.make_data();
  const StableSpeed s =
      largest_stable_speed(slip, *slip_data, spec_at(25, 0, 35 * deg, 36), ground);
  EXPECT_FALSE(s.found);
  EXPECT_TRUE(std::isnan(s.alpha));
  EXPECT_EQ(s.stable_alphas, 0);
  EXPECT_TRUE(std::isnan(s.alpha_lowest));
}

TEST(StableSpeed, AnEnergyBelowTheScanHasNoStablePoint) {
  HybridModel model = backward_slipic();
  const std::unique_ptr<StepData> data = model.make_data();
  const StableSpeed s = largest_stable_speed(model, *data, spec_at(5, 0, 10 * deg, 3), ground);
  EXPECT_FALSE(s.found);  // 5 J lifts 5.4 kg to 0.094 m, below the scan's 0.2 m
}

std::string message_of(const StableSpeedSpec& spec) {
  HybridModel model = backward_slipic();
  const std::unique_ptr<StepData> data = model.make_data();
  try {
    largest_stable_speed(model, *data, spec, ground);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(StableSpeed, BadInputNamesTheParameter) {
  StableSpeedSpec s = spec_at(35, 0.1, 0.1, 5);
  EXPECT_EQ(message_of(s), "alpha_max must be > alpha_min = 0.1, got 0.1");
  s = spec_at(35, -2, 0.1, 5);
  EXPECT_EQ(message_of(s), "alpha_min must be in (-pi/2, pi/2), got -2");
  s = spec_at(NAN, 0, 0.1, 5);
  EXPECT_EQ(message_of(s), "E must be finite, got nan");
  s = spec_at(35, 0, 0.1, 1);
  EXPECT_EQ(message_of(s), "n_alpha must be in [2, 100000], got 1");
  s = spec_at(35, 0, 0.1, 5);
  s.y_max = 0.1;
  EXPECT_EQ(message_of(s), "y_min, y_max must be finite with y_min < y_max, got [0.2, 0.1]");
  s = spec_at(35, 0, 0.1, 5);
  s.n_heights = 1;
  EXPECT_EQ(message_of(s), "n_heights must be in [2, 100000], got 1");
  s = spec_at(35, 0, 0.1, 5);
  s.refinements = -1;
  EXPECT_EQ(message_of(s), "refinements must be in [0, 20], got -1");
  s = spec_at(35, 0, 0.1, 5);
  s.k = -4000;
  EXPECT_EQ(message_of(s), "k must be > 0 and finite, got -4000");
}

}  // namespace
}  // namespace hoplab
