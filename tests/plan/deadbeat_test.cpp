#include "hoplab/plan/deadbeat.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "support/step_once.hpp"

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
  const std::unique_ptr<StepData> slip_data = slip.make_data();
  DeadbeatPlanner planner(std::make_shared<HybridModel>(slip), alpha_options());
  FlatTerrain ground(0);
  Plan plan = planner.plan({0, 0.5, 2.5}, {0.5, 0.0}, ground);
  // The fixed-point search of the analysis layer is a separate computation of the same alpha.
  auto periodic = periodic_alpha(slip, *slip_data, {0, 0.5, 2.5}, 5 * kDeg, 40 * kDeg, ground);
  ASSERT_EQ(periodic.size(), 1u);
  EXPECT_NEAR(plan.command.alpha, periodic[0].value, 1e-9);
  EXPECT_TRUE(plan.feasible);
  EXPECT_NEAR(plan.predicted.y, 0.5, 1e-10);
}

TEST(Deadbeat, SlipHoldsTheApexOverTheFig4Terrain) {
  HybridModel slip = slip_model();
  DeadbeatPlanner planner(std::make_shared<HybridModel>(slip), alpha_options());
  PolylineTerrain terrain = step_terrain(
      {{0, 0}, {1.25, -0.08}, {2.65, 0.08}, {3.65, 0.02}, {4.85, 0.05}, {6.35, -0.08}});
  CommandSequence commands({{1, 0.5, 2.5, {}}});
  std::vector<Plan> plans;
  HybridModel runner = slip_model();  // a separate model executes the plans
  const std::unique_ptr<StepData> runner_data = runner.make_data();
  TrajectoryResult run =
      run_trajectory(runner, *runner_data, {0, 0.5, 2.5},
                     planned_command_law(planner, commands, terrain, &plans), 6, terrain, 1e-3);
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
  DeadbeatPlanner planner(std::make_shared<HybridModel>(slip), options);
  FlatTerrain ground(0);
  Plan plan = planner.plan({0, 0.5, 2.5}, {0.48, 0.0}, ground);
  ASSERT_TRUE(plan.command.k);
  StepCommand command;
  command.alpha = 24 * kDeg;
  command.k = plan.command.k;
  EXPECT_NEAR(test::step_once(slip_model(), {0, 0.5, 2.5}, command, ground).apex.y, 0.48, 1e-9);
}

TEST(Deadbeat, UnreachableTargetIsAnErrorOrTheFlaggedClosest) {
  HybridModel slip = slip_model();
  FlatTerrain ground(0);
  const Apex apex{0, 0.5, 2.5};
  const HopTarget too_low{0.15, 0.0};  // SLIP's next apex stays above 0.2 m at 5-40 deg
  DeadbeatPlanner strict(std::make_shared<HybridModel>(slip), alpha_options());
  Infeasibility why;
  try {
    strict.plan(apex, too_low, ground);
    FAIL();
  } catch (const InfeasibleHop& e) {
    why = e.infeasibility();
    EXPECT_EQ(why.constraint, "height");
    EXPECT_EQ(std::string(e.what()).rfind("no plan for the hop (height): target.y = 0.15 m", 0), 0u)
        << e.what();
  }
  PlannerOptions options = alpha_options();
  options.closest_when_infeasible = true;
  DeadbeatPlanner lenient(std::make_shared<HybridModel>(slip), options);
  Plan plan = lenient.plan(apex, too_low, ground);
  EXPECT_FALSE(plan.feasible);
  // No alpha of a fine scan comes closer than the chosen one, nor below the reachable range's
  // end that the explanation reports (refined between grid points: near the scan's lowest);
  // its distance from the target is the y_tolerance a plan needs.
  HybridModel probe = slip_model();
  double lowest = INFINITY;
  for (double alpha = 5 * kDeg; alpha <= 40 * kDeg + 1e-12; alpha += 0.05 * kDeg) {
  const std::unique_ptr<StepData> probe_data = probe.make_data();
    StepCommand command;
    command.alpha = alpha;
    StepResult r = probe.step(*probe_data, apex, command, ground);
    if (r.ok) {
      EXPECT_GE(std::abs(r.apex.y - 0.15), std::abs(plan.miss) - 1e-9) << alpha;
      lowest = std::min(lowest, r.apex.y);
    }
  }
  EXPECT_LE(why.apex_min, lowest + 1e-9);
  EXPECT_NEAR(why.apex_min, lowest, 1e-3);
  EXPECT_NEAR(why.y_tolerance_needed, why.apex_min - 0.15, 1e-12);
}

TEST(Deadbeat, AnAlphaThatCannotTakeTheEnergyChangeIsSkippedNotFatal) {
  // Issue 13: some scanned alphas leave too little reach for dE = 0.1 J of pre-compression;
  // the plan takes one that can.
  HybridModel slipic = slipic_model();
  DeadbeatPlanner planner(std::make_shared<HybridModel>(slipic), alpha_options());
  const Plan plan = planner.plan({0, 0.5, 2.5}, {0.5, 0.1}, FlatTerrain(0));
  EXPECT_TRUE(plan.feasible);
  EXPECT_DOUBLE_EQ(plan.command.dE, 0.1);
  const StepResult check =
      test::step_once(slipic_model(), {0, 0.5, 2.5}, plan.command, FlatTerrain(0));
  ASSERT_TRUE(check.ok) << check.detail;
  EXPECT_NEAR(check.apex.y, 0.5, 1e-9);
  const double E = 5.4 * (9.81 * 0.5 + 0.5 * 2.5 * 2.5);
  EXPECT_NEAR(5.4 * (9.81 * check.apex.y + 0.5 * check.apex.vx * check.apex.vx), E + 0.1, 1e-8);
}

TEST(Deadbeat, APlanDependsOnlyOnItsInputs) {
  // Two roots on flat ground at this apex; a planner asked about another apex in between must
  // answer the first question as a fresh one does (no memory of its last root).
  HybridModel slip = slip_model();
  PlannerOptions options = alpha_options();
  options.alpha_max = 60 * kDeg;
  DeadbeatPlanner used(std::make_shared<HybridModel>(slip), options),
      fresh(std::make_shared<HybridModel>(slip), options);
  const Apex apex{0, 0.5, 2.5};
  const Plan first = used.plan(apex, {0.5, 0.0}, FlatTerrain(0));
  used.plan({0, 0.6, 2.0}, {0.45, 0.0}, FlatTerrain(0));
  EXPECT_EQ(used.plan(apex, {0.5, 0.0}, FlatTerrain(0)).command.alpha, first.command.alpha);
  EXPECT_EQ(fresh.plan(apex, {0.5, 0.0}, FlatTerrain(0)).command.alpha, first.command.alpha);
  // `near` picks among the roots explicitly.
  const Plan far = used.plan(apex, {0.5, 0.0}, FlatTerrain(0), 60 * kDeg);
  EXPECT_GE(far.command.alpha, first.command.alpha);
}

// The planned SLIP foothold from the Fig. 2 apex on level ground, and a 5 cm step down 1 cm
// after it: the exact plan lands 1 cm from the edge.
struct NearEdge {
  double foothold;
  PolylineTerrain terrain;
};
NearEdge edge_after_the_foothold(const HybridModel& model) {
  DeadbeatPlanner plain(std::make_shared<HybridModel>(model), alpha_options());
  const double x = plain.plan({0, 0.5, 2.5}, {0.5, 0.0}, FlatTerrain(0)).foothold_x;
  return {x, step_terrain({{0, 0}, {x + 0.01, -0.05}})};
}

TEST(Deadbeat, AFootholdMarginTradesApexHeightOrSpeedAndFlagsThePlan) {
  HybridModel slipic = slipic_model();
  const NearEdge edge = edge_after_the_foothold(slipic);
  const double riser = edge.foothold + 0.01;
  PlannerOptions options = alpha_options();
  options.foothold_margin = 0.03;
  // Without tolerances nothing lands 3 cm from the edge at the target: infeasible, by name.
  try {
    DeadbeatPlanner(std::make_shared<HybridModel>(slipic), options)
        .plan({0, 0.5, 2.5}, {0.5, 0.0}, edge.terrain);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("foothold_margin = 0.03 m"), std::string::npos)
        << e.what();
  }
  struct Trade {
    double y_tolerance, vx_tolerance;
  };
  // The apex is sensitive to alpha: moving the foothold 2 cm costs 7.5 cm of apex height, or
  // 0.19 m/s of apex speed through the energy.
  for (const Trade t : {Trade{0.08, 0.0}, Trade{0.0, 0.3}, Trade{0.08, 0.3}}) {
    options.y_tolerance = t.y_tolerance;
    options.vx_tolerance = t.vx_tolerance;
    const Plan plan = DeadbeatPlanner(std::make_shared<HybridModel>(slipic), options)
                          .plan({0, 0.5, 2.5}, {0.5, 0.0}, edge.terrain);
    EXPECT_TRUE(plan.adjusted);
    EXPECT_TRUE(plan.feasible);
    // Checked on a step of its own: the foothold clears the riser by the margin, the apex is
    // within the tolerance that was traded.
    const StepResult r = test::step_once(slipic_model(), {0, 0.5, 2.5}, plan.command, edge.terrain);
    ASSERT_TRUE(r.ok) << r.detail;
    EXPECT_GE(std::abs(r.touchdown.foot_x - riser), 0.03 - 1e-9);
    EXPECT_NEAR(plan.edge_distance, std::abs(r.touchdown.foot_x - riser), 1e-9);
    const double E0 = 5.4 * (9.81 * 0.5 + 0.5 * 2.5 * 2.5);
    const double E1 = 5.4 * (9.81 * r.apex.y + 0.5 * r.apex.vx * r.apex.vx);
    if (plan.command.dE == 0) {  // the height traded, the energy kept
      EXPECT_GT(t.y_tolerance, 0);
      EXPECT_LE(std::abs(r.apex.y - 0.5), t.y_tolerance + 1e-9);
      EXPECT_NEAR(E1, E0, 1e-8);
    } else {  // the speed traded at the target height
      EXPECT_GT(t.vx_tolerance, 0);
      EXPECT_NEAR(r.apex.y, 0.5, 1e-8);
      EXPECT_LE(std::abs(r.apex.vx - 2.5), t.vx_tolerance + 1e-9);
      EXPECT_NEAR(E1, E0 + plan.command.dE, 1e-8);
    }
  }
}

TEST(Deadbeat, LookaheadKeepsARunOverRoughGroundOnSafeFootholds) {
  // Ten random step terrains, 8 planned SLIPic hops each: looking one hop ahead, every run
  // finds a foothold 3 cm from every riser at every hop (checked here against the profile).
  LegParams long_leg;
  long_leg.thigh = {1.2, 0.25, 0.075, 0.004};
  long_leg.shank = {0.6, 0.25, 0.10, 0.002};
  SlipicParams params;
  params.leg = long_leg;
  HybridModel slipic = slipic_model(params);
  PlannerOptions options = alpha_options();
  options.alpha_min = 0.5 * kDeg;
  options.alpha_max = 45 * kDeg;
  options.foothold_margin = 0.03;
  options.y_tolerance = 0.003;
  options.vx_tolerance = 0.2;
  options.lookahead = 1;
  int complete = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const PolylineTerrain terrain = random_step_terrain(seed, 10, 0.6, 0.05);
    DeadbeatPlanner planner(std::make_shared<HybridModel>(slipic), options);
    const CommandSequence commands({{1, 0.5, 2.0, {}}});
    HybridModel runner = slipic_model(params);
    const std::unique_ptr<StepData> runner_data = runner.make_data();
    const TrajectoryResult run = run_trajectory(
        runner, *runner_data, {0, 0.5, 2.0},
        planned_command_law(planner, commands, terrain, nullptr, 8), 8, terrain, 1e-2);
    if (!run.ok) continue;
    ++complete;
    for (const StepResult& step : run.steps) {
      EXPECT_LE(std::abs(step.apex.y - 0.5), 0.003 + 1e-9) << seed;
      const auto& v = terrain.vertices();
      for (std::size_t i = 0; i + 1 < v.size(); ++i) {
        if (v[i].x != v[i + 1].x) continue;  // not a riser
        EXPECT_GE(std::abs(step.touchdown.foot_x - v[i].x), 0.03 - 1e-9) << seed;
      }
    }
  }
  EXPECT_EQ(complete, 10);
}

TEST(Deadbeat, BadInput) {
  HybridModel slip = slip_model();
  FlatTerrain ground(0);
  DeadbeatPlanner planner(std::make_shared<HybridModel>(slip), alpha_options());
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
  EXPECT_THROW(DeadbeatPlanner(std::make_shared<HybridModel>(slip), reversed), InputError);
  PlannerOptions steep = alpha_options();
  steep.alpha_max = 2;
  EXPECT_THROW(DeadbeatPlanner(std::make_shared<HybridModel>(slip), steep), InputError);
  // Margins and tolerances: negative, not finite, or meaningless for the target.
  auto with = [&](auto set) {
    PlannerOptions o = alpha_options();
    set(o);
    return o;
  };
  const std::pair<const char*, PlannerOptions> bad[] = {
      {"foothold_margin must be >= 0", with([](PlannerOptions& o) { o.foothold_margin = -0.01; })},
      {"foothold_margin must be finite", with([](PlannerOptions& o) { o.foothold_margin = NAN; })},
      {"y_tolerance must be >= 0", with([](PlannerOptions& o) { o.y_tolerance = -1e-3; })},
      {"vx_tolerance must be finite", with([](PlannerOptions& o) { o.vx_tolerance = INFINITY; })},
      {"lookahead must be 0, 1 or 2", with([](PlannerOptions& o) { o.lookahead = 3; })},
  };
  for (const auto& [message, options] : bad) {
    try {
      DeadbeatPlanner(std::make_shared<HybridModel>(slip), options);
      ADD_FAILURE() << message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
  auto plan_error = [&](const PlannerOptions& o, const Terrain& terrain) {
    try {
      DeadbeatPlanner(std::make_shared<HybridModel>(slip), o)
          .plan({0, 0.5, 2.5}, {0.5, 0.0}, terrain);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(plan_error(with([](PlannerOptions& o) { o.y_tolerance = 0.6; }), FlatTerrain(0))
                .rfind("y_tolerance must be < the target apex's height above the ground, 0.5 m", 0),
            0u);
  EXPECT_EQ(plan_error(with([](PlannerOptions& o) { o.vx_tolerance = 3; }), FlatTerrain(0))
                .rfind("vx_tolerance must be < the target apex speed 2.5 m/s", 0),
            0u);
  class Function final : public Terrain {
   public:
    double height(double) const override { return 0; }
  } function;
  EXPECT_EQ(plan_error(with([](PlannerOptions& o) { o.foothold_margin = 0.03; }), function)
                .rfind("foothold_margin must be 0 on a terrain without a profile", 0),
            0u);
}

}  // namespace
}  // namespace hoplab
