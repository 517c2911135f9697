// The receding-horizon planner (horizon > 1) and the explanation of a hop without a plan.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "support/step_once.hpp"

namespace hoplab {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kMargin = 0.03, kYTolerance = 0.003, kVxTolerance = 0.2;

// The leg (0.25 m segments) and its foothold-aware options.
SlipicParams short_leg() {
  SlipicParams params;
  params.leg.thigh = {1.2, 0.25, 0.075, 0.004};
  params.leg.shank = {0.6, 0.25, 0.10, 0.002};
  return params;
}

PlannerOptions aware(int horizon) {
  PlannerOptions options;
  options.alpha_min = 0.5 * kDeg;
  options.alpha_max = 45 * kDeg;
  options.foothold_margin = kMargin;
  options.y_tolerance = kYTolerance;
  options.vx_tolerance = kVxTolerance;
  options.horizon = horizon;
  return options;
}

PolylineTerrain rough(std::uint64_t seed) {
  return random_step_terrain(seed, 10, 0.5, 0.06);
}

struct PlannedRun {
  std::vector<Plan> plans;
  Infeasibility why;
  TrajectoryResult result;
};

// 8 hops at 2.2 m/s from a 0.5 m apex at x0, planned with SLIPic and run with SLIPic.
PlannedRun planned_run(std::uint64_t seed, int horizon, double x0) {
  const PolylineTerrain terrain = rough(seed);
  HybridModel planning = slipic_model(short_leg()), runner = slipic_model(short_leg());
  DeadbeatPlanner planner(std::make_shared<HybridModel>(planning), aware(horizon));
  const CommandSequence commands({{1, 0.5, 2.2, {}}});
  std::vector<Plan> plans;
  Infeasibility why;
  TrajectoryResult result = run_trajectory(
      runner, *runner.make_data(), {x0, 0.5, 2.2},
      planned_command_law(planner, commands, terrain, &plans, 8, &why), 8, terrain, 1e-2);
  return {std::move(plans), std::move(why), std::move(result)};
}

// The smallest distance of x from a riser of the profile (checked here, not with foothold.hpp).
double distance_to_riser(const PolylineTerrain& terrain, double x) {
  double best = INFINITY;
  const auto& v = terrain.vertices();
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    if (v[i].x == v[i + 1].x) best = std::min(best, std::abs(x - v[i].x));
  return best;
}

TEST(Horizon, OnFlatGroundTwoHopsChooseTheOneHopPlan) {
  // Holding the apex is free (cost 0) at every hop: the first hop of the best two-hop plan is
  // the one-hop planner's exact root.
  HybridModel model = slipic_model(short_leg());
  FlatTerrain ground(0);
  PlannerOptions one = aware(1), two = aware(2);
  one.foothold_margin = two.foothold_margin = 0;
  const Plan a = DeadbeatPlanner(std::make_shared<HybridModel>(model), one)
                     .plan({0, 0.5, 2.2}, {0.5, 0}, ground);
  const Plan b = DeadbeatPlanner(std::make_shared<HybridModel>(model), two)
                     .plan({0, 0.5, 2.2}, {0.5, 0}, ground);
  EXPECT_EQ(a.command.alpha, b.command.alpha);
  EXPECT_EQ(b.horizon_hops, 2);
  EXPECT_LT(b.horizon_cost, 1e-6);  // the effort term only (dE = 0)
  EXPECT_FALSE(b.adjusted);
}

TEST(Horizon, AHorizonOfOneIsTheDefaultAndTheOneHopPlanner) {
  // horizon = 1 (the default) runs the one-hop planner's code (DeadbeatPlanner::plan_one_hop),
  // so its plans are today's; a run with the default options and one with horizon = 1 agree.
  EXPECT_EQ(PlannerOptions{}.horizon, 1);
  for (std::uint64_t seed : {1, 2, 3}) {
    const PlannedRun a = planned_run(seed, 1, -0.25);
    PlannerOptions defaults = aware(1);
    defaults.horizon = PlannerOptions{}.horizon;
    const PolylineTerrain terrain = rough(seed);
    HybridModel planning = slipic_model(short_leg()), runner = slipic_model(short_leg());
    DeadbeatPlanner planner(std::make_shared<HybridModel>(planning), defaults);
    const CommandSequence commands({{1, 0.5, 2.2, {}}});
    std::vector<Plan> plans;
    run_trajectory(runner, *runner.make_data(), {-0.25, 0.5, 2.2},
                   planned_command_law(planner, commands, terrain, &plans, 8), 8, terrain, 1e-2);
    ASSERT_EQ(plans.size(), a.plans.size());
    for (std::size_t i = 0; i < plans.size(); ++i) {
      EXPECT_EQ(plans[i].command.alpha, a.plans[i].command.alpha);
      EXPECT_EQ(plans[i].command.dE, a.plans[i].command.dE);
    }
  }
}

TEST(Horizon, WhereTheOneHopPlannerDeadEndsTwoHopsCross) {
  // Random steps started 0.25 m before the terrain: the one-hop planner (no lookahead) takes a
  // plan from whose apex the next hop has none; two hops planned jointly give up speed or
  // height on the first to keep a foothold for the second, and win it back.
  int crossed = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const PlannedRun one = planned_run(seed, 1, -0.25);
    if (one.result.ok || one.result.steps.size() < 2) continue;  // not a dead end ahead
    EXPECT_EQ(one.why.constraint, "foothold") << seed;
    const PlannedRun two = planned_run(seed, 2, -0.25);
    EXPECT_TRUE(two.result.ok) << seed << ": " << two.result.detail;
    if (!two.result.ok) continue;
    ++crossed;
    const PolylineTerrain terrain = rough(seed);
    bool traded = false;
    for (const StepResult& step : two.result.steps) {
      EXPECT_LE(std::abs(step.apex.y - 0.5), kYTolerance + 1e-9) << seed;
      EXPECT_LE(std::abs(step.apex.vx - 2.2), kVxTolerance + 1e-9) << seed;
      EXPECT_GE(distance_to_riser(terrain, step.touchdown.foot_x), kMargin - 1e-9) << seed;
      traded = traded || std::abs(step.apex.vx - 2.2) > 1e-6 || std::abs(step.apex.y - 0.5) > 1e-6;
    }
    EXPECT_TRUE(traded) << seed;  // else the one-hop planner would have crossed too
  }
  EXPECT_GE(crossed, 1);
}

TEST(Horizon, AForcedFirstFootholdIsExplainedAsTheFootholdConstraint) {
  // Started at x = 0, the first foothold hardly moves with alpha and may fall on the edge at
  // x = 0.5 m. The seeds where the first hop has no plan are found here, and each must be
  // explained as a foothold constraint (the target height is reachable), confirmed by a fine
  // scan of alpha: every step that reaches the target (within y_tolerance) lands within the
  // margin of a riser, or fails.
  HybridModel model = slipic_model(short_leg());
  int forced = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const PolylineTerrain terrain = rough(seed);
    DeadbeatPlanner planner(std::make_shared<HybridModel>(model), aware(1));
    try {
      planner.plan({0, 0.5, 2.2}, {0.5, 0}, terrain);
      continue;
    } catch (const InfeasibleHop& e) {
      ++forced;
      const Infeasibility& why = e.infeasibility();
      EXPECT_EQ(why.constraint, "foothold") << e.what();
      EXPECT_EQ(std::string(e.what()).find("must be reachable"), std::string::npos);
      EXPECT_LE(why.apex_min, 0.5);
      EXPECT_GE(why.apex_max, 0.5);
      EXPECT_LE(why.foothold_min, 0.5);
      EXPECT_GE(why.foothold_max, 0.5);
      bool covered = false;
      for (const auto& [lo, hi] : why.blocked) covered = covered || (lo <= 0.5 && 0.5 <= hi);
      EXPECT_TRUE(covered) << e.what();
      EXPECT_GT(why.vx_tolerance_needed, kVxTolerance);
      HybridModel probe = slipic_model(short_leg());
      for (double alpha = 0.5 * kDeg; alpha <= 45 * kDeg; alpha += 0.1 * kDeg) {
        StepCommand command;
        command.alpha = alpha;
        const StepResult r = test::step_once(probe, {0, 0.5, 2.2}, command, terrain);
        if (r.ok && std::abs(r.apex.y - 0.5) <= kYTolerance) {
          EXPECT_LT(distance_to_riser(terrain, r.touchdown.foot_x), kMargin) << alpha;
        }
      }
    }
  }
  EXPECT_GE(forced, 1);
}

TEST(Horizon, BadInput) {
  HybridModel model = slipic_model();
  const std::pair<int, int> bad[] = {{0, 0}, {kMaxHorizon + 1, 0}, {2, 1}};
  const char* messages[] = {"horizon must be a whole number from 1 to 4 (hops), got 0",
                            "horizon must be a whole number from 1 to 4 (hops), got 5",
                            "lookahead must be 0 with horizon > 1"};
  for (int i = 0; i < 3; ++i) {
    PlannerOptions options = aware(bad[i].first);
    options.lookahead = bad[i].second;
    try {
      DeadbeatPlanner(std::make_shared<HybridModel>(model), options);
      ADD_FAILURE() << messages[i];
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(messages[i], 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace hoplab
