#include "hoplab/core/terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hoplab {
namespace {

// A sloped profile answered only through the sampled default.
class Slope : public Terrain {
 public:
  double height(double x) const override { return 0.1 * x - 0.05; }
};

TEST(FlatTerrain, ContactTimeIsTheFreeFallTime) {
  FlatTerrain ground(0.2);
  BallisticPath path{0.0, 1.0, 2.0, 0.0, 9.81};
  auto t = ground.first_contact(path, 0.0, 10.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, std::sqrt(2 * 0.8 / 9.81), 1e-15);
  EXPECT_FALSE(ground.first_contact(path, 0.0, 0.1));  // horizon too short
}

TEST(Terrain, SampledContactMatchesClosedForm) {
  // y0 + vy t - g t^2/2 = 0.1 (x0 + vx t) - 0.05, solved as a quadratic here.
  BallisticPath path{0.0, 0.6, 1.5, 0.5, 9.81};
  double a = 0.5 * 9.81, b = 0.1 * 1.5 - 0.5, c = -0.05 - 0.6;
  double expected = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  auto t = Slope().first_contact(path, 0.0, 5.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, expected, 1e-13);
}

TEST(Terrain, StepRiserIsHitAtItsFace) {
  // A wall at x = 0.5 higher than the whole path: contact where the path reaches x = 0.5.
  struct Wall : Terrain {
    double height(double x) const override { return x < 0.5 ? 0.0 : 2.0; }
  } wall;
  BallisticPath path{0.0, 1.0, 2.0, 0.0, 9.81};
  auto t = wall.first_contact(path, 0.0, 0.45);
  ASSERT_TRUE(t);
  EXPECT_NEAR(path.x(*t), 0.5, 1e-12);
}

}  // namespace
}  // namespace hoplab
