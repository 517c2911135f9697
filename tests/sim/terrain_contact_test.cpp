// The foot against the terrain in closed form: a sphere of radius r against the profile lowered
// by r, checked against distances worked out by hand for level ground, a riser's face, a step's
// corner and a slope, for exact profiles and for a sampled function h(x).
#include "hoplab/sim/terrain_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/terrain.hpp"

namespace hoplab {
namespace {

constexpr double r = 1e-3;

// A step up from 0 to 0.05 m at x = 1 as an exact profile.
class StepUp final : public Terrain {
 public:
  double height(double x) const override { return x < 1 ? 0.0 : 0.05; }
  const std::vector<TerrainVertex>* profile() const override { return &vertices_; }

 private:
  std::vector<TerrainVertex> vertices_{{1, 0}, {1, 0.05}};
};

// The slope h = 0.2 x, once with its profile and once as a bare function to be sampled.
class Slope : public Terrain {
 public:
  explicit Slope(bool with_profile) : with_profile_(with_profile) {}
  double height(double x) const override { return 0.2 * x; }
  const std::vector<TerrainVertex>* profile() const override {
    return with_profile_ ? &vertices_ : nullptr;
  }

 private:
  bool with_profile_;
  std::vector<TerrainVertex> vertices_{{-1000, -200}, {1000, 200}};
};

TEST(TerrainContact, LevelGroundTouchesAtTheTerrainHeight) {
  FlatTerrain ground(0.1);
  TerrainContact contact(ground, r);
  EXPECT_FALSE(contact.contact({3.0, 0.1 + 1e-6}));
  const auto c = contact.contact({3.0, 0.1 - 2e-4});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->clearance, -2e-4, 1e-15);
  EXPECT_NEAR(c->normal.x(), 0, 1e-15);
  EXPECT_NEAR(c->normal.y(), 1, 1e-15);
  // No window: the same anywhere along x.
  EXPECT_NEAR(contact.nearest({2.5e5, 0.1 + 0.02}, 0.05).clearance, 0.02, 1e-9);
}

TEST(TerrainContact, TheSphereMeetsARisersFaceAndRoundsItsCorner) {
  StepUp step;
  TerrainContact contact(step, r);
  // Ahead of the riser, below its (lowered) top: the face at x = 1 is met at x = 1 - r.
  EXPECT_FALSE(contact.contact({1 - 1.01 * r, 0.02}));
  const auto face = contact.contact({1 - 0.5 * r, 0.02});
  ASSERT_TRUE(face);
  EXPECT_NEAR(face->clearance, -0.5 * r, 1e-15);
  EXPECT_NEAR(face->normal.x(), -1, 1e-15);
  EXPECT_NEAR(face->point.x(), 1, 1e-15);
  // Over the lower side, 0.6 r before the edge: the corner (1, 0.05 - r) is met once the centre
  // is within r of it, at 0.05 - r + sqrt(r^2 - (0.6 r)^2) = 0.05 - 0.2 r.
  const Vec2 corner(1, 0.05 - r);
  EXPECT_FALSE(contact.contact({1 - 0.6 * r, 0.05 - 0.19 * r}));
  const auto edge = contact.contact({1 - 0.6 * r, 0.05 - 0.21 * r});
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->point.x(), corner.x(), 1e-15);
  EXPECT_NEAR(edge->point.y(), corner.y(), 1e-15);
  const Vec2 out = (Vec2(1 - 0.6 * r, 0.05 - 0.21 * r) - corner).normalized();
  EXPECT_NEAR(edge->normal.x(), out.x(), 1e-12);
  EXPECT_NEAR(edge->normal.y(), out.y(), 1e-12);
  // On the upper level away from the edge it is level ground again.
  EXPECT_NEAR(contact.nearest({1.3, 0.05 + 1e-4}, 0.01).clearance, 1e-4, 1e-15);
}

TEST(TerrainContact, ASampledFunctionGivesTheExactProfilesContact) {
  Slope exact(true), sampled(false);
  TerrainContact a(exact, r), b(sampled, r);
  // The slope's normal is (-0.2, 1) / |.|; the clearance of a point is its distance to the
  // lowered line minus r.
  const Vec2 n = Vec2(-0.2, 1).normalized();
  for (double x : {-3.7, 0.0123, 42.5}) {
    const Vec2 foot(x, 0.2 * x + 3e-4);
    const double by_hand = (foot - Vec2(x, 0.2 * x - r)).dot(n) - r;
    for (const TerrainContact* contact : {&a, &b}) {
      const FootContact c = contact->nearest(foot, 0.01);
      EXPECT_NEAR(c.clearance, by_hand, 1e-12) << x;
      EXPECT_NEAR(c.normal.x(), n.x(), 1e-9) << x;
      EXPECT_NEAR(c.normal.y(), n.y(), 1e-9) << x;
    }
  }
}

}  // namespace
}  // namespace hoplab
