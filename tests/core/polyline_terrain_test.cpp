#include "hoplab/core/polyline_terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The same profile answered only through height(): Terrain's sampled default contact search.
class SampledOnly : public Terrain {
 public:
  explicit SampledOnly(const Terrain& inner) : inner_(inner) {}
  double height(double x) const override { return inner_.height(x); }

 private:
  const Terrain& inner_;
};

// Fig. 4 terrain (figures.md).
PolylineTerrain fig4() {
  return step_terrain(
      {{0, 0}, {1.25, -0.08}, {2.65, 0.08}, {3.65, 0.02}, {4.85, 0.05}, {6.35, -0.08}});
}

TEST(StepTerrain, HeightsAreThoseOfFig4) {
  PolylineTerrain t = fig4();
  EXPECT_EQ(t.height(-1), 0.0);
  EXPECT_EQ(t.height(1.0), 0.0);
  EXPECT_EQ(t.height(1.25), -0.08);  // right-continuous at a step
  EXPECT_EQ(t.height(3.0), 0.08);
  EXPECT_EQ(t.height(5.0), 0.05);
  EXPECT_EQ(t.height(100), -0.08);
  EXPECT_FALSE(t.flat(nullptr));
}

TEST(PolylineTerrain, ClosedFormContactMatchesSampling) {
  PolylineTerrain slope({{0, 0}, {1, 0.1}, {1, 0.3}, {2, -0.2}, {3, -0.2}});
  PolylineTerrain steps = fig4();
  for (const Terrain* terrain :
       {static_cast<const Terrain*>(&slope), static_cast<const Terrain*>(&steps)}) {
    for (double x0 : {-0.5, 0.3, 0.9, 1.2, 2.5, 3.6, 4.7, 6.0}) {
      for (double vx : {-1.5, 0.0, 0.7, 2.5}) {
        BallisticPath path{x0, 0.6, vx, 0.3, 9.81};
        auto exact = terrain->first_contact(path, 0.0, 2.0);
        auto sampled = SampledOnly(*terrain).first_contact(path, 0.0, 2.0);
        ASSERT_EQ(exact.has_value(), sampled.has_value()) << x0 << " " << vx;
        if (exact) {
          EXPECT_NEAR(*exact, *sampled, 1e-12) << x0 << " " << vx;
          // At contact the path is on the ground, or at a riser face between its two heights.
          double x = path.x(*exact), y = path.y(*exact);
          EXPECT_LE(y, terrain->height(x) + 1e-9);
        }
      }
    }
  }
}

TEST(StepTerrain, FootHitsTheRiserFace) {
  // Falling towards a step up at x = 1.25 + ... : the wall of the 0.08 m step at x = 2.65.
  PolylineTerrain t = fig4();
  BallisticPath path{2.5, 0.05, 2.0, 0.0, 9.81};  // 0.05 m high, below the next level 0.08
  auto contact = t.first_contact(path, 0.0, 1.0);
  ASSERT_TRUE(contact);
  EXPECT_NEAR(path.x(*contact), 2.65, 1e-12);
}

TEST(PolylineTerrain, ASpikeNarrowerThanRoundingIsMetOnlyBelowItsTop) {
  // Issue 27: a 5 cm spike 1e-20 m wide gave a CoG path 44 cm above it a contact (a false
  // fall): the slope 5e18 multiplied a distance of metres. Its top and its foot are where an
  // independent computation puts them: a path crossing x = 0 above 0.05 m passes, below it
  // stops at x = 0.
  PolylineTerrain spike({{-1, 0}, {0, 0}, {1e-20, 0.05}, {2e-20, 0}, {1, 0}});
  for (double vx : {2.5, -2.5}) {
    const double x0 = vx > 0 ? -0.3 : 0.3;
    BallisticPath over{x0, 0.49, vx, 0.0, 9.81};  // at x = 0: 0.49 - 4.905 (0.12)^2 = 0.42 m
    const auto false_contact = spike.first_contact(over, 0.0, 0.2);
    EXPECT_FALSE(false_contact) << vx << " at t = " << false_contact.value_or(-1);
    BallisticPath under{x0 / 6, 0.03, vx, 0.0, 9.81};  // 0.028 m at x = 0: meets the spike
    auto contact = spike.first_contact(under, 0.0, 0.2);
    ASSERT_TRUE(contact) << vx;
    EXPECT_NEAR(under.x(*contact), 0.0, 1e-15);
  }
}

TEST(PolylineTerrain, CoordinatesBeyondAMillionKilometresAreRefused) {
  // Issue 27: x from -1e308 to 1e308 loaded as finite, and the heights between were NaN.
  try {
    PolylineTerrain({{-1e308, 0}, {1e308, 1}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x[1] must be a number in [-1e9, 1e9] m, got -1e308");
  }
  EXPECT_THROW(PolylineTerrain({{0, -1e308}, {1, 1e308}}), InputError);
  PolylineTerrain wide({{-1e9, -1e9}, {1e9, 1e9}});
  EXPECT_DOUBLE_EQ(wide.height(0.5), 0.5);
}

TEST(StepTerrain, BadInput) {
  EXPECT_THROW(step_terrain({}), InputError);
  try {
    step_terrain({{0, 0}, {1, 0.1}, {0.5, 0.2}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "steps[3].x must be > the previous x = 1, got 0.5");
  }
  EXPECT_THROW(PolylineTerrain({{0, 0}, {0, 1}, {0, 2}}), InputError);
  EXPECT_THROW(PolylineTerrain({{0, NAN}}), InputError);
}

TEST(RandomSteps, SeededAndBounded) {
  PolylineTerrain a = random_step_terrain(7, 10, 0.5, 0.05);
  PolylineTerrain b = random_step_terrain(7, 10, 0.5, 0.05);
  PolylineTerrain c = random_step_terrain(8, 10, 0.5, 0.05);
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  bool differs = false;
  for (std::size_t i = 0; i < a.vertices().size(); ++i) {
    EXPECT_EQ(a.vertices()[i].h, b.vertices()[i].h);
    EXPECT_LE(std::abs(a.vertices()[i].h), 0.05);
    differs = differs || a.vertices()[i].h != c.vertices()[i].h;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.height(0.25), 0.0);  // flat run-up
  EXPECT_EQ(a.vertices().size(), 1u + 2u * 19u);
  EXPECT_THROW(random_step_terrain(1, 10, 0, 0.1), InputError);
  // Heights and lengths no leg could meet (issue 13: max_height = 1e308 gave infinite risers).
  EXPECT_THROW(random_step_terrain(1, 10, 0.5, 1e308), InputError);
  EXPECT_THROW(random_step_terrain(1, 10, 0.5, 11), InputError);
  EXPECT_THROW(random_step_terrain(1, 2e6, 10, 0.1), InputError);
  EXPECT_NO_THROW(random_step_terrain(1, 10, 0.5, 10));
}

TEST(TerrainCsv, ReadsProfileAndRejectsBadFiles) {
  char pattern[] = "/tmp/hoplab-terrain-XXXXXX";
  std::string dir = mkdtemp(pattern);
  std::ofstream(dir + "/ok.csv") << "x,h\n0,0\n1,0.1\n\n2,0\n";
  PolylineTerrain t = read_terrain_csv(dir + "/ok.csv");
  EXPECT_DOUBLE_EQ(t.height(0.5), 0.05);
  EXPECT_DOUBLE_EQ(t.height(1.5), 0.05);
  std::ofstream(dir + "/bad.csv") << "x,h\n0,0\n1,abc\n";
  try {
    read_terrain_csv(dir + "/bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("h must be a number, got \"abc\" at " + dir + "/bad.csv:3"),
        std::string::npos);
  }
  std::ofstream(dir + "/noheader.csv") << "a,b\n0,0\n";
  EXPECT_THROW(read_terrain_csv(dir + "/noheader.csv"), InputError);
  EXPECT_THROW(read_terrain_csv(dir + "/missing.csv"), InputError);
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace hoplab
