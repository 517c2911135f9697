// The planner's swing rule (swing_meets_step) against a brute-force sampling of its 45-degree
// foot path over the profile.
#include "hoplab/model/foothold.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/core/polyline_terrain.hpp"

namespace hoplab {
namespace {

// Whether the path rising at 45 degrees from (x, h(x)) passes less than `clearance` above
// ground higher than h(x) + 1 mm anywhere in the next metre, sampled every 0.1 mm (the rule's
// geometry, not its code: it looks only at risers, this at every sample, so a slope up would
// count here; the terrains below have none).
bool sampled_meets(const Terrain& terrain, double x, double clearance) {
  const double ground = terrain.height(x);
  for (double d = 1e-4; d <= 1.0; d += 1e-4)
    if (terrain.height(x + d) > ground + 1e-3 && ground + d - terrain.height(x + d) < clearance)
      return true;
  return false;
}

TEST(SwingRule, AgreesWithTheSampledFootPath) {
  const PolylineTerrain steps = random_step_terrain(7, 6, 0.4, 0.08);
  const GappedTerrain gapped(std::make_shared<PolylineTerrain>(steps), {{2.1, 2.3}});
  int met = 0, checked = 0;
  for (const Terrain* terrain :
       {static_cast<const Terrain*>(&steps), static_cast<const Terrain*>(&gapped)})
    for (double x = 0.013; x < 5; x += 0.0117)
      for (const double clearance : {0.005, 0.01, 0.03}) {
        // Away from the sampling's resolution at a boundary case.
        const bool rule = swing_meets_step(*terrain, x, clearance);
        if (rule != sampled_meets(*terrain, x, clearance + 2e-4) &&
            rule != sampled_meets(*terrain, x, clearance - 2e-4))
          ADD_FAILURE() << "x = " << x << ", clearance " << clearance;
        met += rule;
        ++checked;
      }
  EXPECT_GT(met, checked / 20);  // both answers occur
  EXPECT_LT(met, checked - checked / 20);
}

TEST(SwingRule, OnlyStepsUpAheadCount) {
  const PolylineTerrain up = step_terrain({{0, 0}, {1.0, 0.05}});
  const PolylineTerrain down = step_terrain({{0, 0}, {1.0, -0.05}});
  EXPECT_TRUE(swing_meets_step(up, 0.95, 0.01));      // 5 cm ahead, 5 cm up: under the line
  EXPECT_FALSE(swing_meets_step(up, 0.93, 0.01));     // 7 cm ahead: 2 cm over the top
  EXPECT_FALSE(swing_meets_step(up, 1.05, 0.01));     // behind the foot
  EXPECT_FALSE(swing_meets_step(down, 0.995, 0.01));  // a step down, however near
  EXPECT_FALSE(swing_meets_step(up, 0.95, 0));        // 0: no rule
}

}  // namespace
}  // namespace hoplab
