#include "hoplab/model/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

bool has_time(const std::vector<double>& t, double value) {
  return std::any_of(t.begin(), t.end(), [&](double x) { return x == value; });
}

TEST(Trajectory, SampledEveryDtAndAtEachEvent) {
  HybridModel model = slip_model();
  std::vector<int> hops;
  AlphaLaw alpha = [&](int hop, const Apex&) {
    hops.push_back(hop);
    return 24.3 * deg;
  };
  TrajectoryResult r = run_trajectory(model, {0, 0.5, 2.5}, alpha, 3, FlatTerrain(0), 1e-3);
  ASSERT_TRUE(r.ok) << r.detail;
  EXPECT_EQ(hops, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(r.trace.names(), model.trajectory_columns());
  const auto& t = r.trace.column("t");
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  EXPECT_TRUE(std::adjacent_find(t.begin(), t.end()) == t.end());  // no duplicate rows
  double offset = 0;
  for (const StepResult& s : r.steps) {
    EXPECT_TRUE(has_time(t, offset + s.touchdown.t));
    EXPECT_TRUE(has_time(t, offset + s.liftoff.t));
    offset += s.flight_time + s.stance_time;
    EXPECT_TRUE(has_time(t, offset));  // the apex
  }
  EXPECT_DOUBLE_EQ(t.back(), offset);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_LE(t[i] - t[i - 1], 1e-3 + 1e-12);
  // The grid: every multiple of dt is present.
  int on_grid = 0;
  for (double x : t) on_grid += std::abs(x / 1e-3 - std::round(x / 1e-3)) < 1e-9;
  EXPECT_GE(on_grid, static_cast<int>(offset / 1e-3) - 1);

  const auto& E = r.trace.column("E_total");
  for (double e : E) EXPECT_NEAR(e, E.front(), 1e-9 * E.front());
  // Stance rows: foot fixed, l below l0, F_leg = k (l0 - l); flight rows: no spring energy.
  const auto& phase = r.trace.column("phase");
  const auto& l = r.trace.column("l");
  const auto& F = r.trace.column("F_leg");
  const auto& Es = r.trace.column("E_spring");
  int stance_rows = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (phase[i] == 1) {
      ++stance_rows;
      EXPECT_LE(l[i], 0.3 + 1e-12);
      EXPECT_NEAR(F[i], 4000 * (0.3 - l[i]), 1e-9);
    } else {
      EXPECT_EQ(Es[i], 0.0);
    }
  }
  EXPECT_GT(stance_rows, 3 * 100);  // ~0.11 s stances at 1 ms
  EXPECT_TRUE(r.trace.metadata().contains("model"));
}

TEST(Trajectory, StopsAtTheFirstFailureKeepingTheTrace) {
  HybridModel model = slip_model();
  AlphaLaw alpha = [](int hop, const Apex&) { return hop < 2 ? 24.3 * deg : 80 * deg; };
  TrajectoryResult r = run_trajectory(model, {0, 0.5, 2.5}, alpha, 5, FlatTerrain(0), 1e-2);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.steps.size(), 2u);
  EXPECT_NE(r.failure, Failure::none);
  EXPECT_NE(r.detail.find("hop 2"), std::string::npos);
  EXPECT_GT(r.trace.row_count(), 10u);
}

TEST(Trajectory, CvodePathRecordsTheSameEvents) {
  SlipParams p;
  p.stance.integrator = StanceIntegratorKind::cvode;
  HybridModel cvode = slip_model(p);
  HybridModel odeint = slip_model();
  AlphaLaw alpha = [](int, const Apex&) { return 24.3 * deg; };
  auto a = run_trajectory(odeint, {0, 0.5, 2.5}, alpha, 2, FlatTerrain(0), 5e-3);
  auto b = run_trajectory(cvode, {0, 0.5, 2.5}, alpha, 2, FlatTerrain(0), 5e-3);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.trace.row_count(), b.trace.row_count());
  const auto& ya = a.trace.column("y");
  const auto& yb = b.trace.column("y");
  for (std::size_t i = 0; i < ya.size(); ++i) EXPECT_NEAR(ya[i], yb[i], 1e-8);
}

TEST(Trajectory, BadInput) {
  HybridModel model = slip_model();
  AlphaLaw alpha = [](int, const Apex&) { return 0.3; };
  EXPECT_THROW(run_trajectory(model, {0, 0.5, 2}, alpha, 0, FlatTerrain(0), 1e-3), InputError);
  EXPECT_THROW(run_trajectory(model, {0, 0.5, 2}, alpha, 2, FlatTerrain(0), 0), InputError);
  EXPECT_THROW(run_trajectory(model, {0, 0.5, 2}, alpha, 2, FlatTerrain(0), NAN), InputError);
  AlphaLaw bad = [](int, const Apex&) { return 3.0; };
  EXPECT_THROW(run_trajectory(model, {0, 0.5, 2}, bad, 2, FlatTerrain(0), 1e-3), InputError);
}

}  // namespace
}  // namespace hoplab
