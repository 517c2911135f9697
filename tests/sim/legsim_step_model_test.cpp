// The simulated leg through the step interface: the generic analysis finds on it what it finds
// on SLIPic, the model the controller imposes.
#include "hoplab/sim/legsim_step_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/analysis/sweep.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

TEST(LegSimStepModel, ApexMapFollowsSlipic) {
  LegSimStepModel leg{LegSimParams{}};
  const std::unique_ptr<StepData> leg_data = leg.make_data();
  HybridModel slipic = slipic_model();
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  FlatTerrain ground(0);
  StepCommand command;
  command.alpha = 18.5 * deg;
  const double E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5 * 2.5;
  for (double y : {0.45, 0.5, 0.55}) {
    ApexMapResult a = apex_map(leg, *leg_data, y, E, command, ground);
    ApexMapResult b = apex_map(slipic, *slipic_data, y, E, command, ground);
    ASSERT_TRUE(a.ok && b.ok) << a.detail << b.detail;
    EXPECT_NEAR(a.y, b.y, 2e-3) << y;  // the per-hop equivalence of Fig. 2
  }
  EXPECT_EQ(leg.name(), "legsim");
  EXPECT_DOUBLE_EQ(leg.mass(), slipic.mass());
}

TEST(LegSimStepModel, PeriodicAlphaIsSlipics) {
  LegSimStepModel leg{LegSimParams{}};
  const std::unique_ptr<StepData> leg_data = leg.make_data();
  HybridModel slipic = slipic_model();
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  FlatTerrain ground(0);
  const Apex apex{0, 0.5, 2.5};
  auto on_leg = periodic_alpha(leg, *leg_data, apex, 16 * deg, 21 * deg, ground, 6);
  auto on_model = periodic_alpha(slipic, *slipic_data, apex, 16 * deg, 21 * deg, ground, 6);
  ASSERT_EQ(on_leg.size(), 1u);
  ASSERT_EQ(on_model.size(), 1u);
  EXPECT_NEAR(on_leg[0].value, on_model[0].value, 0.3 * deg);
}

TEST(LegSimStepModel, FailuresComeBackAsResultsAndTrajectoriesRecordRows) {
  LegSimStepModel leg{LegSimParams{}};
  const std::unique_ptr<StepData> leg_data = leg.make_data();
  StepCommand command;
  command.alpha = 0.3;
  StepResult r = leg.step(*leg_data, {0, 0.5, 2.5}, command, FlatTerrain(-1000));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::no_touchdown);
  Trace trace(leg.trajectory_columns());
  StepRecorder recorder{&trace, 1e-3, 2.0, true};
  command.alpha = 18.5 * deg;
  StepResult ok = leg.step(*leg_data, {0, 0.5, 2.5}, command, FlatTerrain(0), &recorder);
  ASSERT_TRUE(ok.ok);
  ASSERT_GT(trace.row_count(), 100u);
  EXPECT_EQ(trace.column("t").front(), 2.0);  // rows shifted by the recorder's offset
}

TEST(LegSimStepModel, SweepsRunItOnEveryWorkerWithTheSerialResult) {
  // Each copy has its own ODE world: a stability map on two workers gives the bits of one.
  LegSimStepModel leg{LegSimParams{}};
  EXPECT_TRUE(leg.thread_safe());
  StabilityMapSpec spec;
  spec.alpha_min = 18 * deg;
  spec.alpha_max = 19 * deg;
  spec.n_alpha = 2;
  spec.k_min = 3900;
  spec.k_max = 4100;
  spec.n_k = 2;
  spec.E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5 * 2.5;
  spec.y_min = 0.45;
  spec.y_max = 0.6;
  spec.n_heights = 4;
  const FlatTerrain ground(0);
  const Study study = sweep_study(stability_map_sweep(leg, spec), ground);
  EXPECT_TRUE(study.thread_safe);
  EngineOptions options;
  options.workers = 1;
  const StudyResult one = run_study(study, options);
  options.workers = 2;
  const StudyResult two = run_study(study, options);
  ASSERT_EQ(two.end, StudyEnd::complete);
  ASSERT_EQ(two.cells_done, 4u);
  std::size_t values = 0;
  for (std::size_t c = 0; c < 4; ++c) {
    const std::vector<double>& a = one.cells[c].rows.values;
    const std::vector<double>& b = two.cells[c].rows.values;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i, ++values)
      EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << "cell " << c;
  }
  EXPECT_GE(values, 20u);
}

}  // namespace
}  // namespace hoplab
