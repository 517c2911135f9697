#include "hoplab/analysis/return_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/sweep.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "support/reference_slip.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;
const FlatTerrain ground(0);
// Fig. 2 apex: 0.5 m at 2.5 m/s.
const double E_fig2 = 5.4 * (9.81 * 0.5 + 0.5 * 2.5 * 2.5);

StepCommand at(double alpha) {
  StepCommand c;
  c.alpha = alpha;
  return c;
}

TEST(Analysis, ApexSpeedFollowsTheEnergy) {
  HybridModel model = slip_model();
  EXPECT_NEAR(apex_speed(model, 0.5, E_fig2), 2.5, 1e-14);
  try {
    apex_speed(model, 0.9, E_fig2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("energy level too low for the height"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("E must be"), std::string::npos);
  }
}

TEST(Analysis, ApexMapMatchesTheReference) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  auto leg = reference::linear_leg(5.4, 4000, 0.3);
  for (double y : {0.35, 0.45, 0.55}) {
    ApexMapResult r = apex_map(model, *data, y, E_fig2, at(24 * deg), ground);
    auto ref = reference::step(leg, y, apex_speed(model, y, E_fig2), 24 * deg);
    ASSERT_EQ(r.ok, ref.ok);
    if (r.ok) {
      EXPECT_NEAR(r.y, ref.y, 1e-9);
    }
  }
  ApexMapResult fail = apex_map(model, *data, 0.5, E_fig2, at(70 * deg), ground);
  EXPECT_FALSE(fail.ok);
  EXPECT_NE(fail.failure, Failure::none);
  EXPECT_THROW(apex_map(model, *data, 0.2, E_fig2, at(0.3), ground),
               InputError);  // below touchdown
  EXPECT_THROW(apex_map(model, *data, 0.9, E_fig2, at(0.3), ground), InputError);  // energy too low
  EXPECT_THROW(apex_map(model, *data, NAN, E_fig2, at(0.3), ground), InputError);
  EXPECT_THROW(apex_map(model, *data, 0.5, INFINITY, at(0.3), ground), InputError);
  EXPECT_THROW(apex_map(model, *data, 0.5, E_fig2, at(1.6), ground), InputError);
}

// Paper Fig. 2: plain SLIP needs alpha ~ 24.3 deg for the apex 0.5 m at 2.5 m/s.
TEST(Analysis, PeriodicAlphaReproducesFig2) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  auto roots = periodic_alpha(model, *data, {0, 0.5, 2.5}, 15 * deg, 35 * deg, ground);
  ASSERT_FALSE(roots.empty());
  bool near_paper = false;
  for (const auto& s : roots) {
    near_paper |= std::abs(s.value - 24.3 * deg) < 0.5 * deg;
    // Independent check: the reference step returns to the same apex.
    auto ref = reference::step(reference::linear_leg(5.4, 4000, 0.3), 0.5, 2.5, s.value);
    ASSERT_TRUE(ref.ok);
    EXPECT_NEAR(ref.y, 0.5, 1e-9);
    EXPECT_NEAR(ref.vx, 2.5, 1e-8);
  }
  EXPECT_TRUE(near_paper) << roots.front().value / deg;
  // The stiffness search at that alpha finds k = 4000 back.
  double alpha = roots.front().value;
  auto ks = periodic_k(model, *data, {0, 0.5, 2.5}, alpha, 2000, 8000, ground);
  bool found = false;
  for (const auto& s : ks) found |= std::abs(s.value - 4000) < 1e-4;
  EXPECT_TRUE(found);
  EXPECT_THROW(periodic_alpha(model, *data, {0, 0.2, 2.5}, 10 * deg, 30 * deg, ground), InputError);
  EXPECT_THROW(periodic_alpha(model, *data, {0, 0.5, 2.5}, 30 * deg, 10 * deg, ground), InputError);
  EXPECT_THROW(periodic_alpha(model, *data, {0, 0.5, 2.5}, 10 * deg, 2.0, ground), InputError);
  EXPECT_THROW(periodic_k(model, *data, {0, 0.5, 2.5}, alpha, -1, 8000, ground), InputError);
}

// Wide stiffness brackets: k_max = 9.2e18 returned a k that is not periodic (its bracket was
// "refined" to 1e-12 k_max = 9e6 N/m at once), and k_max = 1e308 found nothing (64 values over
// 305 decades step from a failing k = 400 straight to 2.8e7). Every k returned must bring the
// reference SLIP back to its apex, and the wide searches must find the narrow search's root.
TEST(Analysis, PeriodicKOverWideBracketsReturnsOnlyVerifiedRoots) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  const double alpha = 24.3 * deg;
  auto narrow = periodic_k(model, *data, {0, 0.5, 2.5}, alpha, 2000, 8000, ground);
  ASSERT_EQ(narrow.size(), 1u);
  for (double k_max : {9.2e18, 1e308}) {
    SCOPED_TRACE(k_max);
    auto wide = periodic_k(model, *data, {0, 0.5, 2.5}, alpha, 400, k_max, ground);
    ASSERT_FALSE(wide.empty());
    bool has_narrow_root = false;
    for (const auto& s : wide) {
      auto ref = reference::step(reference::linear_leg(5.4, s.value, 0.3), 0.5, 2.5, alpha);
      ASSERT_TRUE(ref.ok) << s.value;
      EXPECT_NEAR(ref.y, 0.5, 1e-8) << s.value;
      has_narrow_root |= std::abs(s.value - narrow.front().value) < 1e-9 * s.value;
    }
    EXPECT_TRUE(has_narrow_root);
  }
  // Bounds whose ratio overflows a double still scan (no k = inf).
  EXPECT_NO_THROW(periodic_k(model, *data, {0, 0.5, 2.5}, alpha, 1e-300, 1e308, ground));
}

TEST(Analysis, HumanScalePeriodicAlpha) {
  SlipParams p;
  p.m = 80;
  p.spring.k = 20000;
  p.l0 = 1;
  HybridModel model = slip_model(p);
  const std::unique_ptr<StepData> data = model.make_data();
  auto roots = periodic_alpha(model, *data, {0, 1.0, 5.0}, 15 * deg, 35 * deg, ground);
  ASSERT_FALSE(roots.empty());
  for (const auto& s : roots) {
    auto ref = reference::step(reference::linear_leg(80, 20000, 1), 1.0, 5.0, s.value);
    ASSERT_TRUE(ref.ok);
    EXPECT_NEAR(ref.y, 1.0, 1e-9);
  }
}

TEST(Analysis, FixedPointsAndSlopes) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  auto leg = reference::linear_leg(5.4, 4000, 0.3);
  auto fps = fixed_points(model, *data, at(24.3 * deg), E_fig2, 0.28, 0.75, 80, ground);
  ASSERT_FALSE(fps.empty());
  for (const FixedPoint& p : fps) {
    // Fixed point of the independent reference map.
    auto ref = reference::step(leg, p.y, p.vx, 24.3 * deg, true);
    ASSERT_TRUE(ref.ok);
    EXPECT_NEAR(ref.y, p.y, 1e-9);
    EXPECT_NEAR(p.vx, std::sqrt(2 * (E_fig2 - 5.4 * 9.81 * p.y) / 5.4), 1e-12);
    // Slope: Richardson against the variational equation and a plain central difference.
    EXPECT_NEAR(p.slope, ref.slope, 1e-6);
    double h = 3e-5;
    auto P = [&](double y) { return apex_map(model, *data, y, E_fig2, at(24.3 * deg), ground).y; };
    EXPECT_NEAR(p.slope, (P(p.y + h) - P(p.y - h)) / (2 * h), 1e-6);
    EXPECT_EQ(p.stable, std::abs(p.slope) < 1);
  }
  EXPECT_THROW(fixed_points(model, *data, at(0.4), E_fig2, 0.3, 0.9, 50, ground), InputError);
  EXPECT_THROW(fixed_points(model, *data, at(0.4), E_fig2, 0.5, 0.4, 50, ground), InputError);
  EXPECT_THROW(fixed_points(model, *data, at(0.4), E_fig2, 0.3, 0.6, 1, ground), InputError);
  EXPECT_THROW(fixed_points(model, *data, at(0.4), NAN, 0.3, 0.6, 20, ground), InputError);
}

// Fig. 2 alpha at several stiffnesses: some stable fixed point with a basin around it.
TEST(Analysis, BasinOfAStableFixedPoint) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  std::vector<BasinInterval> basins;
  StepCommand command = at(24 * deg);
  for (double k : {4000.0, 6000.0, 8000.0}) {
    command.k = k;
    basins = basin(model, *data, command, 35, 0.26, 0.66, 60, ground);
    if (!basins.empty()) break;
  }
  ASSERT_FALSE(basins.empty());
  for (const BasinInterval& b : basins) {
    EXPECT_TRUE(b.fixed_point.stable);
    EXPECT_LE(b.lower, b.fixed_point.y);
    EXPECT_GE(b.upper, b.fixed_point.y);
    EXPECT_GE(b.measure, b.upper - b.lower - 1e-12);
    // Heights inside return to the fixed point; iterate the map here.
    for (double y : {b.lower + 0.1 * (b.upper - b.lower), b.upper - 0.1 * (b.upper - b.lower)}) {
      for (int i = 0; i < 3000; ++i) {
        ApexMapResult r = apex_map(model, *data, y, 35, command, ground);
        ASSERT_TRUE(r.ok);
        y = r.y;
      }
      EXPECT_NEAR(y, b.fixed_point.y, 1e-6);
    }
  }
}

// Where a basin ends on an unstable fixed point, the edge is found on it (two runs of the map
// instead of a bisection to 1e-9 m), and it is an edge: iterated here, the height just inside
// returns to the stable fixed point and the height just outside does not.
TEST(Analysis, ABasinEdgeOnAnUnstableFixedPointLiesOnIt) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  StepCommand command = at(24 * deg);
  const double tolerance = 1e-9;
  int edges_checked = 0;
  for (double k : {4000.0, 6000.0, 8000.0}) {
    command.k = k;
    const std::vector<FixedPoint> points =
        fixed_points(model, *data, command, 35, 0.26, 0.66, 60, ground);
    const std::vector<BasinInterval> basins =
        basin(model, *data, command, 35, points, 0.26, 0.66, 60, ground, 1000, tolerance);
    for (const BasinInterval& b : basins) {
      for (const FixedPoint& u : points) {
        if (u.stable || u.y <= b.fixed_point.y || u.y - b.upper > 2 * tolerance) continue;
        EXPECT_NEAR(b.upper, u.y, tolerance);
        auto after = [&](double y) -> double {
          for (int i = 0; i < 3000; ++i) {
            ApexMapResult r = apex_map(model, *data, y, 35, command, ground);
            if (!r.ok) return NAN;
            y = r.y;
          }
          return y;
        };
        EXPECT_NEAR(after(b.upper), b.fixed_point.y, 1e-6) << "k " << k;
        const double outside = after(b.upper + tolerance);
        EXPECT_FALSE(std::abs(outside - b.fixed_point.y) < 1e-6) << "k " << k;
        ++edges_checked;
      }
    }
  }
  EXPECT_GE(edges_checked, 1);
}

TEST(Analysis, StabilityMapIsASweepWithoutBasinsAndTheSameForAnyWorkerCount) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  StabilityMapSpec map;
  map.alpha_min = 20 * deg;
  map.alpha_max = 28 * deg;
  map.n_alpha = 3;
  map.k_min = 3000;
  map.k_max = 8000;
  map.n_k = 3;
  map.E = 35;
  map.y_min = 0.26;
  map.y_max = 0.64;
  map.n_heights = 30;
  const SweepSpec spec = stability_map_sweep(model, map);
  ASSERT_EQ(spec.alpha.size(), 3u);
  EXPECT_EQ(spec.alpha[1], 24 * deg);
  EXPECT_EQ(spec.k[2], 8000);
  const Study study = sweep_study(spec, ground);
  EXPECT_EQ(study.value_columns,
            (std::vector<std::string>{"y", "vx", "slope", "stable", "n_fixed"}));
  EngineOptions options;
  options.workers = 1;
  StudyResult one = run_study(study, options);
  options.workers = 2;
  StudyResult two = run_study(study, options);
  ASSERT_EQ(one.cells.size(), 9u);
  for (std::size_t c = 0; c < one.cells.size(); ++c) {
    ASSERT_EQ(one.cells[c].rows.values.size(), two.cells[c].rows.values.size());
    for (std::size_t i = 0; i < one.cells[c].rows.values.size(); ++i)
      EXPECT_TRUE(
          one.cells[c].rows.values[i] == two.cells[c].rows.values[i] ||
          (std::isnan(one.cells[c].rows.values[i]) && std::isnan(two.cells[c].rows.values[i])));
  }
  // Each cell (alpha-major) holds the fixed points found alone, or one NaN row.
  std::size_t points = 0;
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t k = 0; k < 3; ++k) {
      StepCommand command = at(spec.alpha[a]);
      command.k = spec.k[k];
      auto direct = fixed_points(model, *data, command, 35, 0.26, 0.64, 30, ground);
      const CellRows& rows = one.cells[a * 3 + k].rows;
      ASSERT_EQ(rows.row_count(5), std::max<std::size_t>(1, direct.size()));
      EXPECT_EQ(rows.values[4], static_cast<double>(direct.size()));
      for (std::size_t i = 0; i < direct.size(); ++i) {
        EXPECT_EQ(rows.values[i * 5], direct[i].y);
        EXPECT_EQ(rows.values[i * 5 + 2], direct[i].slope);
      }
      points += direct.size();
    }
  EXPECT_GT(points, 0u);
  map.k_min = -1;
  EXPECT_THROW(stability_map_sweep(model, map), InputError);
}

}  // namespace
}  // namespace hoplab
