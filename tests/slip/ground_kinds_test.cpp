// SLIP on the new kinds of ground: on a slope the foot, held at alpha from the apex, falls on a
// parabola and meets the inclined line where the quadratic of the two says (solved here by hand);
// inside a gap the touchdown is the failure in_gap with its reason, and a foothold beside the gap
// is solid ground.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/core/shaped_terrain.hpp"
#include "hoplab/model/foothold.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "support/step_once.hpp"

namespace hoplab {
namespace {

constexpr double kAlpha = 20 * M_PI / 180, kG = 9.81, kL0 = 0.3;
const Apex kApex{0, 0.5, 2.0};

// Where the descending foot meets the line y = h0 + (x - x0) tan(angle): foot (xf + vx t,
// yf - g t^2 / 2), so g/2 t^2 + vx tan t + (h0 + (xf - x0) tan - yf) = 0, the positive root.
double foothold_on_line(double x0, double h0, double angle) {
  const double xf = kL0 * std::sin(kAlpha), yf = kApex.y - kL0 * std::cos(kAlpha);
  const double a = 0.5 * kG, b = kApex.vx * std::tan(angle),
               c = h0 + (xf - x0) * std::tan(angle) - yf;
  const double t = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return xf + kApex.vx * t;
}

StepResult step_on(const Terrain& terrain) {
  SlipParams params;
  params.l0 = kL0;
  return test::step_once(slip_model(params), kApex, {kAlpha, {}, 0}, terrain);
}

TEST(SlipOnSlope, TheFootholdIsTheParabolaMeetingTheInclinedLine) {
  for (double degrees : {-10.0, 5.0, 15.0}) {
    const double angle = degrees * M_PI / 180;
    const PolylineTerrain slope = slope_terrain({angle, 0.0, 5.0, 0.0});
    const StepResult r = step_on(slope);
    ASSERT_TRUE(r.ok) << degrees << " deg: " << r.detail;
    const double x = foothold_on_line(0.0, 0.0, angle);
    EXPECT_NEAR(r.touchdown.foot_x, x, 1e-9) << degrees;
    EXPECT_NEAR(r.touchdown.foot_y, x * std::tan(angle), 1e-9) << degrees;
  }
}

TEST(SlipOnSlope, AnUphillSlopeMeetsTheFootEarlierThanLevelGround) {
  const StepResult level = step_on(FlatTerrain(0.0));
  const StepResult up = step_on(slope_terrain({0.2, 0.0, 5.0, 0.0}));
  ASSERT_TRUE(level.ok && up.ok);
  EXPECT_LT(up.touchdown.t, level.touchdown.t);
  EXPECT_LT(up.touchdown.foot_x, level.touchdown.foot_x);
}

TEST(SlipInGap, ATouchdownInsideAGapIsTheFailureInGap) {
  const double x = foothold_on_line(0.0, 0.0, 0.0);  // the level-ground foothold
  const GappedTerrain gap(std::make_shared<FlatTerrain>(0.0), {{x - 0.05, x + 0.05}});
  const StepResult r = step_on(gap);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::in_gap);
  EXPECT_STREQ(failure_name(r.failure), "in_gap");
  EXPECT_NE(r.detail.find("inside the gap"), std::string::npos) << r.detail;
  // The foot fell into the hole: it meets the far wall below the rim, 5 cm past the foothold.
  EXPECT_NEAR(r.touchdown.foot_x, x + 0.05, 1e-9);
  EXPECT_LT(r.touchdown.foot_y, 0.0);
  // The same gap 5 cm short of the foothold: the foot lands beyond it on solid ground.
  const GappedTerrain before(std::make_shared<FlatTerrain>(0.0), {{x - 0.15, x - 0.05}});
  const StepResult clear = step_on(before);
  ASSERT_TRUE(clear.ok) << clear.detail;
  EXPECT_NEAR(clear.touchdown.foot_x, x, 1e-9);
  // A foothold 0.5 mm from the gap's edge is within the foot radius of an edge.
  const GappedTerrain near(std::make_shared<FlatTerrain>(0.0), {{x - 0.1, x - 5e-4}});
  EXPECT_EQ(step_on(near).failure, Failure::edge_contact);
  EXPECT_NEAR(riser_distance(near, x, 0.01), 5e-4, 1e-12);
  EXPECT_EQ(riser_distance(gap, x, 0.01), 0.0);  // inside a gap
}

TEST(GapEdges, TheNearestGapEdgeOnEitherSideIsTheDistanceAndInsideIsZero) {
  const GappedTerrain t(std::make_shared<FlatTerrain>(0.0), {{3, 4}, {1, 1.5}, {6, 6.2}});
  EXPECT_NEAR(riser_distance(t, 0.9, 1), 0.1, 1e-15);
  EXPECT_NEAR(riser_distance(t, 2.0, 1), 0.5, 1e-15);  // 1.5 on the left, 3 on the right
  EXPECT_NEAR(riser_distance(t, 2.6, 1), 0.4, 1e-15);
  EXPECT_EQ(riser_distance(t, 3.5, 1), 0.0);
  EXPECT_EQ(riser_distance(t, 6.2, 1), 0.0);  // on the edge
  EXPECT_NEAR(riser_distance(t, 6.5, 1), 0.3, 1e-15);
  EXPECT_TRUE(std::isinf(riser_distance(t, 8, 1)));  // beyond the limit
  // A foot flying over a gap passes its edges: the closest of them, as for a riser's corner.
  const BallisticPath level{2.5, 0.1, 2.0, 0.0, 0.0};  // 10 cm above level ground, no gravity
  EXPECT_NEAR(edge_clearance(t, level, 1.0), 0.1, 1e-12);
  EXPECT_TRUE(std::isinf(edge_clearance(t, level, 0.2)));  // up to x = 2.9: no edge passed
}

}  // namespace
}  // namespace hoplab
