// What the planner knows of the ground: a sensing horizon and a noisy map (the run on the truth).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/core/mixed_terrain.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/plan/infeasibility.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double kDeg = M_PI / 180;

SlipicParams short_leg() {
  SlipicParams params;
  params.leg.thigh = {1.2, 0.25, 0.075, 0.004};
  params.leg.shank = {0.6, 0.25, 0.10, 0.002};
  return params;
}

PlannerOptions aware(double margin, double noise, std::uint64_t seed) {
  PlannerOptions options;
  options.alpha_min = 0.5 * kDeg;
  options.alpha_max = 45 * kDeg;
  options.foothold_margin = margin;
  options.y_tolerance = 0.003;
  options.vx_tolerance = 0.2;
  options.horizon = 2;
  options.terrain_noise = noise;
  options.noise_seed = seed;
  return options;
}

TEST(TerrainKnowledge, BeyondTheSensingHorizonTheLastKnownHeightHolds) {
  // A 5 cm step up at x = 2 m: from x = 0 with 0.5 m of sight the planner sees flat ground
  // (its plan is the one on flat ground); with 3 m it sees the step (the plan on the terrain).
  HybridModel model = slipic_model(short_leg());
  const PolylineTerrain step = step_terrain({{0, 0}, {2.0, 0.05}});
  const FlatTerrain flat(0);
  PlannerOptions options = aware(0, 0, 1);
  const Plan on_flat = DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
                           .plan({0, 0.5, 2.2}, {0.5, 0}, flat);
  const Plan on_step = DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
                           .plan({0, 0.5, 2.2}, {0.5, 0}, step);
  options.sensing_horizon = 0.5;
  const Plan near_sighted = DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
                                .plan({0, 0.5, 2.2}, {0.5, 0}, step);
  options.sensing_horizon = 3;
  const Plan far_sighted = DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
                               .plan({0, 0.5, 2.2}, {0.5, 0}, step);
  // (The map is a polyline, the flat ground not: their touchdowns agree to rounding.)
  EXPECT_NEAR(near_sighted.command.alpha, on_flat.command.alpha, 1e-12);
  EXPECT_NEAR(far_sighted.command.alpha, on_step.command.alpha, 1e-12);
  EXPECT_NE(on_flat.command.alpha, on_step.command.alpha);  // the horizon plans two hops
}

TEST(TerrainKnowledge, NoiseFailsAMarginFreePlanAndARobustOneCrosses) {
  // Random steps; the planner's map is off by 2 cm (standard deviation) per step. A plan with
  // no foothold margin puts a foot near an edge, and the error on the step's height moves the
  // touchdown onto the edge (the run on the true ground fails there), where it crosses without
  // the noise; a 6 cm margin keeps the foot clear. The seeds are found here.
  int shown = 0;
  for (std::uint64_t seed = 1; seed <= 10 && shown == 0; ++seed) {
    const PolylineTerrain terrain = random_step_terrain(seed, 10, 0.5, 0.05);
    auto run = [&](double margin, double noise) {
      HybridModel planning = slipic_model(short_leg()), runner = slipic_model(short_leg());
      DeadbeatPlanner planner(std::make_shared<HybridModel>(planning), aware(margin, noise, seed));
      const CommandSequence commands({{1, 0.5, 2.2, {}}});
      return run_trajectory(runner, *runner.make_data(), {-0.25, 0.5, 2.2},
                            planned_command_law(planner, commands, terrain, nullptr, 8), 8, terrain,
                            1e-2);
    };
    const TrajectoryResult noisy = run(0, 0.02);
    if (noisy.ok || noisy.failure != Failure::edge_contact) continue;
    EXPECT_TRUE(run(0, 0).ok) << seed;  // the noise made it fail
    const TrajectoryResult robust = run(0.06, 0.02);
    if (!robust.ok) continue;
    ++shown;
    for (const StepResult& step : robust.steps) EXPECT_TRUE(step.ok);
  }
  EXPECT_GE(shown, 1);
}

// An 8-hop run from x = 0 on random steps (seed), planned on the map with `noise` and the
// robust noise_margin (standard deviations); crossed when every hop completes.
bool crosses(std::uint64_t seed, double noise, double noise_margin) {
  const PolylineTerrain terrain = random_step_terrain(seed, 10, 0.5, 0.05);
  HybridModel planning = slipic_model(short_leg()), runner = slipic_model(short_leg());
  PlannerOptions options = aware(0.03, noise, seed);
  options.noise_margin = noise_margin;
  options.horizon = 3;  // as the benchmark (and its swing rule)
  options.swing_clearance = 0.01;
  DeadbeatPlanner planner(std::make_shared<HybridModel>(planning), options);
  const CommandSequence commands({{1, 0.5, 2.2, {}}});
  const TrajectoryResult run =
      run_trajectory(runner, *runner.make_data(), {0, 0.5, 2.2},
                     planned_command_law(planner, commands, terrain, nullptr, 8), 8, terrain, 1e-2);
  return run.ok && run.steps.size() == 8;
}

TEST(TerrainKnowledge, TheRobustMarginCrossesMoreNoisyMapsThanThePlainOne) {
  // On each noise level, the robust planner (noise_margin 3) crosses at least as many of the
  // seeds as the plain one, and more of them in all: a foot planned clear of the touchdown's
  // shift for a 3-sigma height error stays off the edges on the true ground.
  int plain_total = 0, robust_total = 0;
  for (const double noise : {0.01, 0.02}) {
    int plain = 0, robust = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      plain += crosses(seed, noise, 0);
      robust += crosses(seed, noise, 3);
    }
    EXPECT_GE(robust, plain) << noise;
    plain_total += plain, robust_total += robust;
  }
  EXPECT_GT(robust_total, plain_total);
}

TEST(TerrainKnowledge, OnANoiseFreeMapTheRobustPlanIsThePlainOne) {
  HybridModel model = slipic_model(short_leg());
  const PolylineTerrain terrain = random_step_terrain(3, 10, 0.5, 0.05);
  PlannerOptions options = aware(0.03, 0, 1);
  const Plan plain = DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
                         .plan({0, 0.5, 2.2}, {0.5, 0}, terrain);
  options.noise_margin = 3;
  const Plan robust = DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
                          .plan({0, 0.5, 2.2}, {0.5, 0}, terrain);
  EXPECT_EQ(robust.command.alpha, plain.command.alpha);
  EXPECT_EQ(robust.command.dE, plain.command.dE);
  EXPECT_EQ(robust.foothold_x, plain.foothold_x);
}

TEST(TerrainKnowledge, APlanOnAPartialMapNeverStepsInAGap) {
  // Level ground with gaps of 10 to 20 cm (a mixed terrain of only those two kinds), planned
  // with 1.5 m of sight and a map off by 1 cm per step: the map carries the truth's gaps, so no
  // touchdown of the run on the true ground is inside one (checked here against the gap list),
  // and some hops fly over one (the check is not vacuous).
  MixedTerrainShape shape;
  shape.length = 12;
  shape.max_height = 0;
  shape.max_slope = 0;
  shape.stair_rise = 0;
  int flown_over = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    shape.seed = seed;
    const GappedTerrain terrain = mixed_terrain(shape);
    const std::vector<GapInterval>& gaps = *terrain.gaps();
    ASSERT_FALSE(gaps.empty());
    for (const double noise : {0.0, 0.01}) {
      PlannerOptions options = aware(0.03, noise, seed);
      options.sensing_horizon = 1.5;
      HybridModel planning = slipic_model(short_leg()), runner = slipic_model(short_leg());
      DeadbeatPlanner planner(std::make_shared<HybridModel>(planning), options);
      const CommandSequence commands({{1, 0.5, 2.2, {}}});
      const TrajectoryResult run = run_trajectory(
          runner, *runner.make_data(), {0, 0.5, 2.2},
          planned_command_law(planner, commands, terrain, nullptr, 8), 8, terrain, 1e-2);
      EXPECT_NE(run.failure, Failure::in_gap) << seed << " " << noise << ": " << run.detail;
      double last_foot = -INFINITY;
      for (const StepResult& step : run.steps) {
        const double foot = step.touchdown.foot_x;
        for (const GapInterval& g : gaps) {
          EXPECT_FALSE(foot >= g.begin && foot <= g.end) << seed << " " << noise << ": " << foot;
          if (last_foot < g.begin && foot > g.end) ++flown_over;
        }
        last_foot = step.liftoff.foot_x;
      }
    }
  }
  EXPECT_GE(flown_over, 4);
}

TEST(TerrainKnowledge, AGapOverTheReachableFootholdsIsNamedOnAPartialMap) {
  // A gap from 0.15 to 0.9 m covers every foothold the first hop from x = 0 can reach (0.23 to
  // 0.75 m at 2.2 m/s): no plan, explained as the foothold constraint with the gap named, on
  // the true ground and on a noisy, near-sighted map alike (the map carries the gap).
  const GappedTerrain terrain(
      std::make_shared<PolylineTerrain>(std::vector<TerrainVertex>{{-1, 0}, {5, 0}}),
      {{0.15, 0.9}});
  HybridModel model = slipic_model(short_leg());
  for (const double noise : {0.0, 0.005}) {
    PlannerOptions options = aware(0.03, noise, 3);
    options.horizon = 1;
    if (noise > 0) options.sensing_horizon = 2;
    try {
      DeadbeatPlanner(std::make_shared<HybridModel>(model), options)
          .plan({0, 0.5, 2.2}, {0.5, 0}, terrain);
      ADD_FAILURE() << noise;
    } catch (const InfeasibleHop& e) {
      EXPECT_EQ(e.infeasibility().constraint, "foothold") << e.what();
      EXPECT_NE(std::string(e.what()).find("the gaps [0.15, 0.9] m"), std::string::npos)
          << e.what();
    }
  }
}

PlannerOptions with_noise_margin(double k) {
  PlannerOptions options = aware(0.03, 0.01, 1);
  options.noise_margin = k;
  return options;
}

TEST(TerrainKnowledge, BadInput) {
  HybridModel model = slipic_model();
  const std::pair<const char*, PlannerOptions> bad[] = {
      {"terrain_noise must be >= 0 and finite, got -0.01", aware(0, -0.01, 1)},
      {"terrain_noise must be finite, got nan", aware(0, NAN, 1)},
      {"terrain_noise must be finite, got inf", aware(0, INFINITY, 1)},
      {"noise_margin must be >= 0 and finite, got -1", with_noise_margin(-1)},
      {"noise_margin must be finite, got nan", with_noise_margin(NAN)},
      {"noise_margin must be <= 10 (standard deviations), got 11", with_noise_margin(11)},
  };
  for (const auto& [message, options] : bad) {
    try {
      DeadbeatPlanner(std::make_shared<HybridModel>(model), options);
      ADD_FAILURE() << message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
  PlannerOptions blind = aware(0, 0, 1);
  blind.sensing_horizon = 0;
  try {
    DeadbeatPlanner(std::make_shared<HybridModel>(model), blind);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sensing_horizon must be > 0 m", 0), 0u) << e.what();
  }
  // A map of a function h(x) cannot be offset or cut.
  class Function final : public Terrain {
   public:
    double height(double) const override { return 0; }
  } function;
  PlannerOptions noisy = aware(0, 0.01, 1);
  try {
    DeadbeatPlanner(std::make_shared<HybridModel>(model), noisy)
        .plan({0, 0.5, 2.5}, {0.5, 0}, function);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("terrain_noise must be 0 on a terrain without", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace hoplab
