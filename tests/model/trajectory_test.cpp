#include "hoplab/model/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

bool has_time(const std::vector<double>& t, double value) {
  return std::any_of(t.begin(), t.end(), [&](double x) { return x == value; });
}

TEST(Trajectory, SampledEveryDtAndAtEachEvent) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  std::vector<int> hops;
  AlphaLaw alpha = [&](int hop, const Apex&) {
    hops.push_back(hop);
    return 24.3 * deg;
  };
  TrajectoryResult r = run_trajectory(model, *data, {0, 0.5, 2.5}, alpha, 3, FlatTerrain(0), 1e-3);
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
  const std::unique_ptr<StepData> data = model.make_data();
  AlphaLaw alpha = [](int hop, const Apex&) { return hop < 2 ? 24.3 * deg : 80 * deg; };
  TrajectoryResult r = run_trajectory(model, *data, {0, 0.5, 2.5}, alpha, 5, FlatTerrain(0), 1e-2);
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
  const std::unique_ptr<StepData> cvode_data = cvode.make_data();
  HybridModel odeint = slip_model();
  const std::unique_ptr<StepData> odeint_data = odeint.make_data();
  AlphaLaw alpha = [](int, const Apex&) { return 24.3 * deg; };
  auto a = run_trajectory(odeint, *odeint_data, {0, 0.5, 2.5}, alpha, 2, FlatTerrain(0), 5e-3);
  auto b = run_trajectory(cvode, *cvode_data, {0, 0.5, 2.5}, alpha, 2, FlatTerrain(0), 5e-3);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.trace.row_count(), b.trace.row_count());
  const auto& ya = a.trace.column("y");
  const auto& yb = b.trace.column("y");
  for (std::size_t i = 0; i < ya.size(); ++i) EXPECT_NEAR(ya[i], yb[i], 1e-8);
}

TEST(Trajectory, BadInput) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  AlphaLaw alpha = [](int, const Apex&) { return 0.3; };
  EXPECT_THROW(run_trajectory(model, *data, {0, 0.5, 2}, alpha, 0, FlatTerrain(0), 1e-3),
               InputError);
  EXPECT_THROW(run_trajectory(model, *data, {0, 0.5, 2}, alpha, 2, FlatTerrain(0), 0), InputError);
  EXPECT_THROW(run_trajectory(model, *data, {0, 0.5, 2}, alpha, 2, FlatTerrain(0), NAN),
               InputError);
  EXPECT_THROW(run_trajectory(model, *data, {0, 0.5, 2}, alpha, 2, FlatTerrain(0), 1e-308),
               InputError);
  EXPECT_THROW(run_trajectory(model, *data, {0, 0.5, -2}, alpha, 2, FlatTerrain(0), 1e-3),
               InputError);
  EXPECT_THROW(run_trajectory(model, *data, {2e6, 0.5, 2}, alpha, 2, FlatTerrain(0), 1e-3),
               InputError);
  // A trace that would not fit is refused before anything is allocated, naming its size.
  try {
    run_trajectory(model, *data, {0, 0.5, 2}, alpha, 1000000, FlatTerrain(0), 1e-6);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dt must be large enough that the trace fits in 2 GB"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(" GB)"), std::string::npos) << e.what();
  }
}

// Hops 1 and 2 at the Fig. 2 periodic alpha, then `third` for hop 3.
TrajectoryResult run_with_third_hop(const std::function<StepCommand()>& third, int steps = 4) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  CommandLaw law = [&](int hop, const Apex&) {
    if (hop == 3) return third();
    StepCommand c;
    c.alpha = 24.3 * deg;
    return c;
  };
  return run_trajectory(model, *data, {0, 0.5, 2.5}, law, steps, FlatTerrain(0), 1e-3);
}

TEST(Trajectory, ACommandThatFailsAtHopKKeepsHopsOneToKMinusOne) {
  const TrajectoryResult two = run_with_third_hop({}, 2);
  ASSERT_TRUE(two.ok);
  struct Case {
    std::function<StepCommand()> third;
    Failure failure;
    const char* reason;
  };
  const Case cases[] = {
      {[]() -> StepCommand { throw CommandFailure(Failure::infeasible, "planner: no alpha"); },
       Failure::infeasible, "hop 3: planner: no alpha"},
      {[] {
         StepCommand c;
         c.alpha = 3.0;  // outside (-pi/2, pi/2)
         return c;
       },
       Failure::command_error, "hop 3: alpha must be in (-pi/2, pi/2), got 3"},
      {[] {
         request_interrupt();  // Ctrl-C while hop 3 is planned
         StepCommand c;
         c.alpha = 24.3 * deg;
         return c;
       },
       Failure::interrupted, "hop 3: interrupted"},
  };
  for (const Case& c : cases) {
    const TrajectoryResult r = run_with_third_hop(c.third);
    clear_interrupt();
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.failure, c.failure) << r.detail;
    EXPECT_EQ(r.hop, 3);
    EXPECT_EQ(r.detail.rfind(c.reason, 0), 0u) << r.detail;
    ASSERT_EQ(r.steps.size(), 3u);
    EXPECT_FALSE(r.steps[2].ok);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(r.steps[i].ok);
      EXPECT_EQ(r.steps[i].apex.y, two.steps[i].apex.y);
      EXPECT_EQ(r.steps[i].apex.x, two.steps[i].apex.x);
    }
    // Every row of hops 1 and 2 is there.
    EXPECT_GE(r.trace.row_count(), two.trace.row_count());
    EXPECT_EQ(r.trace.column("t")[two.trace.row_count() - 1], two.trace.column("t").back());
  }
}

}  // namespace
}  // namespace hoplab
