// What SLIP does at step edges and walls: a touchdown on a riser's face or within the foot
// radius of a step edge is the failure edge_contact (unless allowed), and a CoG that meets the
// terrain is a fall. Footholds are worked out by hand from the free fall of the foot.
#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "support/step_once.hpp"

namespace hoplab {
namespace {

constexpr double kAlpha = 24.3 * M_PI / 180, kG = 9.81;
const Apex kApex{0, 0.5, 2.5};

// Where the foot, held at alpha from the apex, meets level ground at height h.
double foothold_on_level(double h) {
  const double foot_y0 = kApex.y - 0.3 * std::cos(kAlpha);
  return 0.3 * std::sin(kAlpha) + kApex.vx * std::sqrt(2 * (foot_y0 - h) / kG);
}

StepResult step_on(const Terrain& terrain, bool allow_edges = false) {
  SlipParams params;
  params.edge.allow_edge_contact = allow_edges;
  return test::step_once(slip_model(params), kApex, {kAlpha, {}, 0}, terrain);
}

TEST(EdgeContact, AFootWithinItsRadiusOfAStepEdgeFails) {
  const double x = foothold_on_level(0.02);
  // Down-step just after the foothold: the foot lands on the upper level 0.5 mm from its edge.
  const StepResult near = step_on(step_terrain({{0, 0.02}, {x + 5e-4, 0}}));
  EXPECT_FALSE(near.ok);
  EXPECT_EQ(near.failure, Failure::edge_contact);
  EXPECT_STREQ(failure_name(near.failure), "edge_contact");
  EXPECT_NEAR(near.touchdown.foot_x, x, 1e-9);
  // 3 mm from the edge is solid ground.
  const StepResult clear = step_on(step_terrain({{0, 0.02}, {x + 3e-3, 0}}));
  EXPECT_TRUE(clear.ok) << clear.detail;
  EXPECT_NEAR(clear.touchdown.foot_x, x, 1e-9);
  // A larger foot makes the same foothold an edge contact.
  SlipParams big_foot;
  big_foot.edge.foot_radius = 5e-3;
  EXPECT_EQ(test::step_once(slip_model(big_foot), kApex, {kAlpha, {}, 0},
                            step_terrain({{0, 0.02}, {x + 3e-3, 0}}))
                .failure,
            Failure::edge_contact);
}

TEST(EdgeContact, AFootOnARisersFaceFailsUnlessEdgesAreAllowed) {
  // A 5 cm step up 1 cm before the level-ground foothold: the descending foot meets its face.
  const double riser = foothold_on_level(0) - 0.01;
  const PolylineTerrain step_up = step_terrain({{0, 0}, {riser, 0.05}});
  const StepResult face = step_on(step_up);
  EXPECT_EQ(face.failure, Failure::edge_contact);
  const StepResult allowed = step_on(step_up, true);
  ASSERT_TRUE(allowed.ok) << allowed.detail;
  EXPECT_NEAR(allowed.touchdown.foot_x, riser, 1e-12);
  EXPECT_GT(allowed.touchdown.foot_y, 0);
  EXPECT_LT(allowed.touchdown.foot_y, 0.05);
}

TEST(EdgeContact, AFootThatGrazesAStepEdgeInFlightFails) {
  // A 5 cm step down placed where the foot, on its way to the lower level, is 0.5 mm above the
  // upper level: its path passes the corner closer than the foot radius.
  const double foot_y0 = kApex.y - 0.3 * std::cos(kAlpha);
  auto x_at_height = [&](double y) {
    return 0.3 * std::sin(kAlpha) + kApex.vx * std::sqrt(2 * (foot_y0 - y) / kG);
  };
  const StepResult grazing = step_on(step_terrain({{0, 0.05}, {x_at_height(0.0505), 0}}));
  EXPECT_EQ(grazing.failure, Failure::edge_contact) << grazing.detail;
  // 5 mm above the corner (about 3 mm from the path across it) the foot clears it.
  const StepResult clear = step_on(step_terrain({{0, 0.05}, {x_at_height(0.055), 0}}));
  ASSERT_TRUE(clear.ok) << clear.detail;
  EXPECT_NEAR(clear.touchdown.foot_x, foothold_on_level(0), 1e-9);
}

TEST(CogInTheGround, AnApexInsideAWallIsAFall) {
  // The case: a 0.48 m wall at x = 0.5; the apex of the hop would lie inside it.
  const PolylineTerrain wall = step_terrain({{0, 0}, {0.5, 0.48}});
  SlipParams params;
  params.edge.allow_edge_contact = true;
  const StepResult r = test::step_once(slip_model(params), {-0.5, 0.467, 2.5}, {0.3, {}, 0}, wall);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::fall) << r.detail;
  // Without the wall the same hop is fine, and its apex is below the wall's top.
  const StepResult open =
      test::step_once(slip_model(params), {-0.5, 0.467, 2.5}, {0.3, {}, 0}, FlatTerrain(0));
  ASSERT_TRUE(open.ok);
  EXPECT_LT(open.apex.y, 0.48);
  EXPECT_GT(open.apex.x, 0.5);
}

}  // namespace
}  // namespace hoplab
