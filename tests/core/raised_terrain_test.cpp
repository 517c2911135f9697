// A terrain raised by an offset: its height, its first contact (against the quadratic solved
// here) and its flatness.
#include "hoplab/core/raised_terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hoplab {
namespace {

class Slope : public Terrain {
 public:
  double height(double x) const override { return 0.1 * x - 0.05; }
};

TEST(RaisedTerrain, HeightIsTheBasePlusTheOffset) {
  const RaisedTerrain raised(std::make_shared<Slope>(), 0.03);
  EXPECT_DOUBLE_EQ(raised.height(2.0), 0.1 * 2.0 - 0.05 + 0.03);
}

TEST(RaisedTerrain, ContactMatchesTheClosedFormOnTheRaisedSlope) {
  // y0 + vy t - g t^2/2 = 0.1 (x0 + vx t) - 0.05 + 0.03, solved as a quadratic.
  const BallisticPath path{0.0, 0.6, 1.5, 0.5, 9.81};
  const double a = 0.5 * 9.81, b = 0.1 * 1.5 - 0.5, c = -0.05 + 0.03 - 0.6;
  const double expected = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const auto t = RaisedTerrain(std::make_shared<Slope>(), 0.03).first_contact(path, 0.0, 5.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, expected, 1e-13);
}

TEST(RaisedTerrain, FlatGroundStaysFlat) {
  double height = 0;
  EXPECT_TRUE(raised_terrain(std::make_shared<FlatTerrain>(0.1), -0.04)->flat(&height));
  EXPECT_DOUBLE_EQ(height, 0.06);
  EXPECT_TRUE(raised_terrain(nullptr, 0.02)->flat(&height));
  EXPECT_DOUBLE_EQ(height, 0.02);
  EXPECT_FALSE(raised_terrain(std::make_shared<Slope>(), 0.02)->flat(nullptr));
}

// Two vertices at x = 1: a riser from 0 to 0.1 m.
class Step : public Terrain {
 public:
  double height(double x) const override { return x < 1 ? 0.0 : 0.1; }
  const std::vector<TerrainVertex>* profile() const override { return &vertices_; }

 private:
  std::vector<TerrainVertex> vertices_ = {{1.0, 0.0}, {1.0, 0.1}};
};

TEST(RaisedTerrain, ProfileIsTheBasesRaised) {
  const RaisedTerrain raised(std::make_shared<Step>(), -0.02);
  ASSERT_NE(raised.profile(), nullptr);
  ASSERT_EQ(raised.profile()->size(), 2u);
  EXPECT_DOUBLE_EQ((*raised.profile())[0].h, -0.02);
  EXPECT_DOUBLE_EQ((*raised.profile())[1].h, 0.08);
  EXPECT_EQ((*raised.profile())[1].x, 1.0);
  EXPECT_EQ(RaisedTerrain(std::make_shared<Slope>(), 0.1).profile(), nullptr);
}

TEST(RaisedTerrain, NoOffsetIsTheBaseItself) {
  const auto base = std::make_shared<Slope>();
  EXPECT_EQ(raised_terrain(base, 0.0), base);
}

}  // namespace
}  // namespace hoplab
