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
  HybridModel slipic = slipic_model();
  FlatTerrain ground(0);
  StepCommand command;
  command.alpha = 18.5 * deg;
  const double E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5 * 2.5;
  for (double y : {0.45, 0.5, 0.55}) {
    ApexMapResult a = apex_map(leg, y, E, command, ground);
    ApexMapResult b = apex_map(slipic, y, E, command, ground);
    ASSERT_TRUE(a.ok && b.ok) << a.detail << b.detail;
    EXPECT_NEAR(a.y, b.y, 2e-3) << y;  // the per-hop equivalence of Fig. 2
  }
  EXPECT_EQ(leg.name(), "legsim");
  EXPECT_DOUBLE_EQ(leg.mass(), slipic.mass());
}

TEST(LegSimStepModel, PeriodicAlphaIsSlipics) {
  LegSimStepModel leg{LegSimParams{}};
  HybridModel slipic = slipic_model();
  FlatTerrain ground(0);
  const Apex apex{0, 0.5, 2.5};
  auto on_leg = periodic_alpha(leg, apex, 16 * deg, 21 * deg, ground, 6);
  auto on_model = periodic_alpha(slipic, apex, 16 * deg, 21 * deg, ground, 6);
  ASSERT_EQ(on_leg.size(), 1u);
  ASSERT_EQ(on_model.size(), 1u);
  EXPECT_NEAR(on_leg[0].value, on_model[0].value, 0.3 * deg);
}

TEST(LegSimStepModel, FailuresComeBackAsResultsAndTrajectoriesRecordRows) {
  LegSimStepModel leg{LegSimParams{}};
  StepCommand command;
  command.alpha = 0.3;
  StepResult r = leg.step({0, 0.5, 2.5}, command, FlatTerrain(-1000));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::no_touchdown);
  Trace trace(leg.trajectory_columns());
  StepRecorder recorder{&trace, 1e-3, 2.0, true};
  command.alpha = 18.5 * deg;
  StepResult ok = leg.step({0, 0.5, 2.5}, command, FlatTerrain(0), &recorder);
  ASSERT_TRUE(ok.ok);
  ASSERT_GT(trace.row_count(), 100u);
  EXPECT_EQ(trace.column("t").front(), 2.0);  // rows shifted by the recorder's offset
}

TEST(LegSimStepModel, SweepsRunItOnOneThread) {
  // Debian's ODE has no thread support (two simulating threads abort the process): the model
  // says so, and a stability map asked for two threads still completes.
  LegSimStepModel leg{LegSimParams{}};
  EXPECT_FALSE(leg.thread_safe());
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
  EXPECT_FALSE(study.thread_safe);
  EngineOptions options;
  options.workers = 2;
  StudyResult result = run_study(study, options);
  EXPECT_EQ(result.end, StudyEnd::complete);
  EXPECT_EQ(result.cells_done, 4u);
}

}  // namespace
}  // namespace hoplab
