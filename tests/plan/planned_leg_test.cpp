// The ODE leg planned hop by hop with SLIPic (paper sec. III.C) over long and uneven ground.
#include <gtest/gtest.h>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

PlannerOptions alpha_options() {
  PlannerOptions options;
  options.alpha_min = 0.5 * M_PI / 180;
  options.alpha_max = 45 * M_PI / 180;
  return options;
}

TEST(PlannedLeg, ARunGoesOnPastAHundredMetres) {
  // The terrain is met wherever the leg goes: no window of terrain geometry around the start.
  const PolylineTerrain terrain = step_terrain({{0, 0}, {500, 0.01}});
  LegSimParams params;
  params.trace_dt = 0.05;
  LegSim sim(params);
  DeadbeatPlanner planner(std::make_shared<HybridModel>(slipic_model(equivalent_slipic(params))),
                          alpha_options());
  const CommandSequence commands({{1, 0.5, 2.5, {}}});
  const LegSimResult r =
      sim.run({0, 0.5, 2.5}, planned_command_law(planner, commands, terrain), 85, terrain);
  ASSERT_TRUE(r.ok) << r.detail;
  ASSERT_EQ(r.hops.size(), 85u);
  EXPECT_GT(r.hops.back().step.apex.x, 100);
  for (const HopRecord& hop : r.hops) EXPECT_NEAR(hop.step.apex.y, 0.5, 5e-3);
}

}  // namespace
}  // namespace hoplab
