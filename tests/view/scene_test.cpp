// The scene of a run (view/run_scene.hpp) and the ground it is drawn on: hops found in a trace
// without a hop column, per-hop labels from the hops list, and terrain profiles with exact
// risers.
#include <gtest/gtest.h>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/view/run_scene.hpp"
#include "hoplab/view/terrain_profile.hpp"
#include "view_support.hpp"

namespace hoplab {
namespace {

TEST(RunScene, HopsOfAPointMassStartAtEachApex) {
  const RunScene scene = build_run_scene(test::slip_input());
  const TrajectoryResult& run = test::slip_run();
  ASSERT_EQ(scene.body, BodyKind::point_mass);
  ASSERT_EQ(scene.hops.size(), 2u);
  // The second hop starts at the first hop's apex: the top of that flight, vy = 0 there.
  const Trace& trace = run.trace;
  const std::size_t apex = test::row_at(trace, scene.hops[1].t_start);
  EXPECT_NEAR(trace.column("vy")[apex], 0.0, 1e-9);
  EXPECT_NEAR(trace.column("y")[apex], run.steps[0].apex.y, 1e-9);
  for (std::size_t h = 0; h < 2; ++h) {
    ASSERT_TRUE(scene.hops[h].t_touchdown.has_value());
    EXPECT_NEAR(scene.hops[h].touchdown_foot.x, run.steps[h].touchdown.foot_x, 1e-9);
    EXPECT_NEAR(scene.hops[h].summary.apex_vx, run.steps[h].apex.vx, 1e-12);
  }
  EXPECT_NEAR(scene.hops[1].touchdown_foot.y, -0.04, 1e-9);
}

TEST(RunScene, LegHopsFollowTheTraceHopColumn) {
  const RunScene scene = build_run_scene(test::leg_input());
  ASSERT_EQ(scene.body, BodyKind::articulated_leg);
  ASSERT_EQ(scene.hops.size(), 2u);
  const Trace& trace = test::leg_run().trace;
  for (const SceneFrame& f : scene.frames)
    EXPECT_EQ(f.hop, static_cast<int>(trace.column("hop")[f.row]));
  EXPECT_NEAR(scene.hops[1].summary.alpha, 18.5 * M_PI / 180, 1e-12);
  // The box holds the whole run and the ground under it.
  for (const SceneFrame& f : scene.frames)
    for (const ViewPoint& p : {f.cog, f.hip, f.knee, f.foot}) {
      EXPECT_GE(p.x, scene.x_min);
      EXPECT_LE(p.x, scene.x_max);
      EXPECT_GE(p.y, scene.y_min);
      EXPECT_LE(p.y, scene.y_max);
    }
  EXPECT_LE(scene.y_min, -0.04);
}

TEST(RunScene, AGapIsDrawnAsAHoleThatRunsOutOfTheFrame) {
  // The SLIP run over the step down, with a gap between its two footholds: the drawn ground goes
  // down the gap's walls to its floor, 2 m down, and the frame stays around the run.
  const TrajectoryResult& run = test::slip_run();
  const double f0 = run.steps[0].touchdown.foot_x, f1 = run.steps[1].touchdown.foot_x;
  const double begin = f0 + 0.4 * (f1 - f0), end = f0 + 0.6 * (f1 - f0);
  const GappedTerrain ground(std::make_shared<PolylineTerrain>(test::step_down()), {{begin, end}});
  RunInput input = test::slip_input();
  input.terrain = terrain_profile(ground, -2.0, 4.0);
  const RunScene scene = build_run_scene(input);
  bool hole = false;
  for (const ViewPoint& v : scene.terrain)
    hole = hole || (v.x >= begin && v.x <= end && v.y < ground.height(begin - 1e-9) - 1.9);
  EXPECT_TRUE(hole);
  EXPECT_GT(scene.y_min, -0.6);
  EXPECT_LE(scene.y_min, -0.04);
}

TEST(RunScene, TheLegComesFromTheTraceMetadataUnlessGiven) {
  const Trace& trace = test::leg_run().trace;
  RunInput input = test::leg_input();
  LegParams longer;
  longer.shank.length = 0.25;
  input.leg = longer;  // not the leg that ran: its feet leave the ground in stance
  EXPECT_THROW(build_run_scene(input), InputError);
  input.leg.reset();
  const RunScene scene = build_run_scene(input);  // the metadata's leg (0.2 m segments)
  const SceneFrame& f = scene.frames[scene.frames.size() / 2];
  const test::Joints j = test::joints_by_hand(trace, f.row, 0.2, 0.2);
  EXPECT_NEAR(f.foot.x, j.foot.x, 1e-12);
  EXPECT_NEAR(f.foot.y, j.foot.y, 1e-12);
}

TEST(RunScene, TracesOfNeitherKindAreNamedInTheError) {
  Trace other({"t", "z"});
  other.push({0.0, 1.0});
  RunInput input;
  input.trace = &other;
  try {
    build_run_scene(input);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.trace must be the trace of a run"),
              std::string::npos);
    EXPECT_NE(std::string(e.what()).find("got columns t, z"), std::string::npos);
  }
}

TEST(TerrainProfile, StepsAreExactAndOtherProfilesSampled) {
  const PolylineTerrain ground = test::step_down();
  const auto steps = terrain_profile(ground, -1.0, 3.0);
  EXPECT_EQ(steps.front().x, -1.0);
  EXPECT_EQ(steps.back().x, 3.0);
  int riser = 0;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    EXPECT_LE(steps[i].x, steps[i + 1].x);
    riser +=
        steps[i].x == 1.0 && steps[i + 1].x == 1.0 && steps[i].y == 0.0 && steps[i + 1].y == -0.04;
  }
  EXPECT_EQ(riser, 1) << "the riser at x = 1 m is vertical";
  for (const ViewPoint& p : steps)
    if (p.x != 1.0) {
      EXPECT_EQ(p.y, ground.height(p.x));
    }
  EXPECT_EQ(terrain_profile(FlatTerrain(0.3), 0, 5).size(), 2u);
  struct Wave final : Terrain {
    double height(double x) const override { return 0.01 * std::sin(x); }
  } wave;
  const auto sampled = terrain_profile(wave, 0.0, 1.0, 0.01);
  ASSERT_EQ(sampled.size(), 101u);
  for (const ViewPoint& p : sampled) EXPECT_DOUBLE_EQ(p.y, 0.01 * std::sin(p.x));
  EXPECT_THROW(terrain_profile(wave, 1.0, 1.0), InputError);
}

}  // namespace
}  // namespace hoplab
