#include "hoplab/plan/deadbeat.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/plan/polyline_terrain.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace hoplab {
namespace {

constexpr double kDeg = M_PI / 180;

PlannerOptions alpha_options() {
  PlannerOptions options;
  options.alpha_min = 5 * kDeg;
  options.alpha_max = 40 * kDeg;
  return options;
}

TEST(Deadbeat, HoldingTheApexOnFlatGroundIsThePeriodicAlpha) {
  HybridModel slip = slip_model();
  DeadbeatPlanner planner(slip, alpha_options());
  FlatTerrain ground(0);
  Plan plan = planner.plan({0, 0.5, 2.5}, {0.5, 0.0}, ground);
  // The fixed-point search of the analysis layer is a separate computation of the same alpha.
  auto periodic = periodic_alpha(slip, {0, 0.5, 2.5}, 5 * kDeg, 40 * kDeg, ground);
  ASSERT_EQ(periodic.size(), 1u);
  EXPECT_NEAR(plan.command.alpha, periodic[0].value, 1e-9);
  EXPECT_TRUE(plan.feasible);
  EXPECT_NEAR(plan.predicted.y, 0.5, 1e-10);
}

TEST(Deadbeat, SlipHoldsTheApexOverTheFig4Terrain) {
  HybridModel slip = slip_model();
  DeadbeatPlanner planner(slip, alpha_options());
  PolylineTerrain terrain = step_terrain(
      {{0, 0}, {1.25, -0.08}, {2.65, 0.08}, {3.65, 0.02}, {4.85, 0.05}, {6.35, -0.08}});
  CommandSequence commands({{1, 0.5, 2.5, {}}});
  std::vector<Plan> plans;
  HybridModel runner = slip_model();  // a separate model executes the plans
  TrajectoryResult run =
      run_trajectory(runner, {0, 0.5, 2.5}, planned_command_law(planner, commands, terrain, &plans),
                     6, terrain, 1e-3);
  ASSERT_TRUE(run.ok) << run.detail;
  ASSERT_EQ(run.steps.size(), 6u);
  bool saw_uneven_ground = false;
  for (const StepResult& step : run.steps) {
    EXPECT_NEAR(step.apex.y, 0.5, 1e-6);
    EXPECT_NEAR(step.apex.vx, 2.5, 1e-5);  // energy conserved, same height: same speed
    saw_uneven_ground = saw_uneven_ground || step.touchdown.foot_y != 0;
  }
  EXPECT_TRUE(saw_uneven_ground);
  EXPECT_EQ(plans.size(), 6u);
}

TEST(Deadbeat, StiffnessControl) {
  HybridModel slip = slip_model();
  PlannerOptions options;
  options.control = PlannerControl::k;
  options.alpha = 24 * kDeg;
  options.k_min = 1000;
  options.k_max = 20000;
  DeadbeatPlanner planner(slip, options);
  FlatTerrain ground(0);
  Plan plan = planner.plan({0, 0.5, 2.5}, {0.48, 0.0}, ground);
  ASSERT_TRUE(plan.command.k);
  StepCommand command;
  command.alpha = 24 * kDeg;
  command.k = plan.command.k;
  EXPECT_NEAR(slip_model().step({0, 0.5, 2.5}, command, ground).apex.y, 0.48, 1e-9);
}

TEST(Deadbeat, UnreachableTargetIsAnErrorOrTheFlaggedClosest) {
  HybridModel slip = slip_model();
  FlatTerrain ground(0);
  const Apex apex{0, 0.5, 2.5};
  const HopTarget too_low{0.15, 0.0};  // SLIP's next apex stays above 0.2 m at 5-40 deg
  DeadbeatPlanner strict(slip, alpha_options());
  try {
    strict.plan(apex, too_low, ground);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("target.y must be reachable"), std::string::npos)
        << e.what();
  }
  PlannerOptions options = alpha_options();
  options.closest_when_infeasible = true;
  DeadbeatPlanner lenient(slip, options);
  Plan plan = lenient.plan(apex, too_low, ground);
  EXPECT_FALSE(plan.feasible);
  // No alpha of a fine scan comes closer than the chosen one.
  HybridModel probe = slip_model();
  for (double alpha = 5 * kDeg; alpha <= 40 * kDeg; alpha += 0.05 * kDeg) {
    StepCommand command;
    command.alpha = alpha;
    StepResult r = probe.step(apex, command, ground);
    if (r.ok) {
      EXPECT_GE(std::abs(r.apex.y - 0.15), std::abs(plan.miss) - 1e-9) << alpha;
    }
  }
}

TEST(Deadbeat, BadInput) {
  HybridModel slip = slip_model();
  FlatTerrain ground(0);
  DeadbeatPlanner planner(slip, alpha_options());
  // Above the energy level.
  EXPECT_THROW(planner.plan({0, 0.5, 2.5}, {0.9, 0.0}, ground), InputError);
  // Plain SLIP cannot change its energy.
  EXPECT_THROW(planner.plan({0, 0.5, 2.5}, {0.5, 5.0}, ground), InputError);
  // A step higher than the apex can reach: every hop fails.
  PolylineTerrain wall = step_terrain({{0, 0}, {0.01, 0.45}});
  try {
    planner.plan({0, 0.5, 2.5}, {0.5, 0.0}, wall);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("completes the hop"), std::string::npos) << e.what();
  }
  PlannerOptions reversed = alpha_options();
  reversed.alpha_max = 0;
  EXPECT_THROW(DeadbeatPlanner(slip, reversed), InputError);
  PlannerOptions steep = alpha_options();
  steep.alpha_max = 2;
  EXPECT_THROW(DeadbeatPlanner(slip, steep), InputError);
}

}  // namespace
}  // namespace hoplab
