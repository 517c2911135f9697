// The new kinds of ground against hand-computed heights: slopes (h + (x - start) tan(angle)),
// stairs (count risers of rise every run), gaps (a floor kGapDepth below the lower edge, with
// risers at the edges), the random mixed terrain (the same per seed, different across seeds);
// and their bad input, each refused naming the option and the rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/core/mixed_terrain.hpp"
#include "hoplab/core/shaped_terrain.hpp"

namespace hoplab {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The message of the InputError that `make` throws ("" when it throws none).
template <typename F>
std::string error_of(F make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SlopeTerrain, HeightsRiseAtTheTangentOfTheAngleBetweenTwoLevels) {
  const double angle = 0.2;
  const PolylineTerrain t = slope_terrain({angle, 1.0, 2.0, 0.1});
  EXPECT_DOUBLE_EQ(t.height(0.5), 0.1);
  EXPECT_NEAR(t.height(1.7), 0.1 + 0.7 * std::tan(angle), 1e-15);
  EXPECT_NEAR(t.height(5.0), 0.1 + 2.0 * std::tan(angle), 1e-15);
  EXPECT_EQ(t.origin()["kind"], "slope");
  // A ballistic point dropped onto the slope meets it where y0 - g t^2/2 = h(x0 + vx t).
  const BallisticPath p{1.2, 1.0, 1.5, 0.0, 9.81};
  const double a = 0.5 * 9.81, b = 1.5 * std::tan(angle), c = 0.1 + 0.2 * std::tan(angle) - 1.0;
  const double t_hit = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(*t.first_contact(p, 0, 2), t_hit, 1e-12);
}

TEST(SlopeTerrain, RefusesASlopeSteeperThanVerticalAndNonFiniteInput) {
  for (double angle : {M_PI / 2, -M_PI / 2, 2.0, kNaN, double(INFINITY)})
    EXPECT_NE(error_of([&] {
                slope_terrain({angle, 0, 1, 0});
              }).find("in (-pi/2, pi/2), got"),
              std::string::npos)
        << angle;
  EXPECT_NE(error_of([] {
              slope_terrain({1.5707963, 0, 1e6, 0});
            }).find("angle"),
            std::string::npos);
  EXPECT_NE(error_of([] { slope_terrain({0.1, 0, 0, 0}); }).find("length"), std::string::npos);
  EXPECT_NE(error_of([] { slope_terrain({0.1, kNaN, 1, 0}); }).find("start"), std::string::npos);
  EXPECT_NE(error_of([] {
              slope_terrain({0.1, 0, 1, INFINITY});
            }).find("h must"),
            std::string::npos);
}

TEST(StairsTerrain, EachTreadIsOneRiseAboveTheLastAndRisersAreStepEdges) {
  StairsShape s;
  s.rise = 0.05, s.run = 0.4, s.count = 3, s.start = 1.0;
  const PolylineTerrain up = stairs_terrain(s);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(up.height(1.0 + 0.4 * i + 0.2), 0.05 * (i + 1), 1e-15);
  EXPECT_DOUBLE_EQ(up.height(0.99), 0.0);
  EXPECT_NEAR(up.height(10), 0.15, 1e-15);
  // Every riser is a pair of vertices at one x (what the edge rules look for).
  int risers = 0;
  const auto& v = up.vertices();
  for (std::size_t i = 0; i + 1 < v.size(); ++i) risers += v[i].x == v[i + 1].x;
  EXPECT_EQ(risers, 3);
  s.direction = StairsDirection::down;
  EXPECT_NEAR(stairs_terrain(s).height(1.9), -0.15, 1e-15);
  s.direction = StairsDirection::up_down;
  s.landing = 1.0;
  const PolylineTerrain both = stairs_terrain(s);
  EXPECT_NEAR(both.height(1.8 + 0.5), 0.15, 1e-15);       // on the landing
  EXPECT_NEAR(both.height(2.8 + 0.2), 0.10, 1e-15);       // first stair down
  EXPECT_NEAR(both.height(2.8 + 0.8 + 0.2), 0.0, 1e-15);  // back at h
  EXPECT_EQ(both.origin()["direction"], "up_down");
}

TEST(StairsTerrain, RefusesBadShapes) {
  auto with = [](auto change) {
    StairsShape s;
    change(s);
    return error_of([&] { stairs_terrain(s); });
  };
  EXPECT_NE(with([](StairsShape& s) { s.rise = 0; }).find("rise must be in (0, 10], got 0"),
            std::string::npos);
  EXPECT_NE(with([](StairsShape& s) { s.run = kNaN; }).find("run"), std::string::npos);
  EXPECT_NE(with([](StairsShape& s) { s.count = 0; }).find("count"), std::string::npos);
  EXPECT_NE(with([](StairsShape& s) { s.landing = -1; }).find("landing"), std::string::npos);
  EXPECT_NE(with([](StairsShape& s) { s.start = INFINITY; }).find("start"), std::string::npos);
}

TEST(GappedTerrain, InsideAGapTheGroundIsAFloorBelowTheLowerEdge) {
  auto steps = std::make_shared<PolylineTerrain>(step_terrain({{0, 0.0}, {2, 0.1}, {4, 0.0}}));
  const GappedTerrain t(steps, {{2.5, 3.0}, {1.0, 1.2}});  // any order
  ASSERT_EQ(t.gaps()->size(), 2u);
  EXPECT_EQ((*t.gaps())[0].begin, 1.0);  // sorted
  EXPECT_DOUBLE_EQ(t.height(0.9), 0.0);
  EXPECT_DOUBLE_EQ(t.height(1.1), -kGapDepth);
  EXPECT_DOUBLE_EQ(t.height(2.7), 0.1 - kGapDepth);
  EXPECT_DOUBLE_EQ(t.height(3.0), 0.1);  // right-continuous: the ground again at the end
  EXPECT_DOUBLE_EQ(t.height(3.5), 0.1);
  EXPECT_EQ(gap_at(t, 1.1), &(*t.gaps())[0]);
  EXPECT_EQ(gap_at(t, 1.3), nullptr);
  EXPECT_DOUBLE_EQ(gap_rim(t, (*t.gaps())[1]), 0.1);
  // The profile has risers at the gaps' edges; a point falling into the gap meets its floor.
  const BallisticPath drop{1.1, 0.5, 0.0, 0.0, 9.81};
  EXPECT_NEAR(*t.first_contact(drop, 0, 5), std::sqrt(2 * (0.5 + kGapDepth) / 9.81), 1e-12);
  // Without a profile (a function terrain) the same heights.
  struct Sloped final : Terrain {
    double height(double x) const override { return 0.1 * x; }
  };
  const GappedTerrain f(std::make_shared<Sloped>(), {{1.0, 1.5}});
  EXPECT_EQ(f.profile(), nullptr);
  EXPECT_DOUBLE_EQ(f.height(1.2), 0.1 - kGapDepth);
  EXPECT_DOUBLE_EQ(f.height(1.6), 0.16);
  EXPECT_EQ(t.origin()["kind"], "with_gaps");
}

TEST(GappedTerrain, RefusesBadGaps) {
  auto flat = std::make_shared<FlatTerrain>(0.0);
  auto steps = std::make_shared<PolylineTerrain>(step_terrain({{0, 0.0}, {2, 0.1}}));
  EXPECT_NE(error_of([&] {
              GappedTerrain(flat, {{1, 1}});
            }).find("gaps[1] must be {begin, end} with begin < end"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              GappedTerrain(flat, {{2, 1}});
            }).find("begin < end"),
            std::string::npos);
  EXPECT_NE(error_of([&] { GappedTerrain(flat, {{0, kNaN}}); }).find("gaps[1]"), std::string::npos);
  EXPECT_NE(error_of([&] {
              GappedTerrain(flat, {{0, 1}, {3, 4}, {0.5, 2}});
            }).find("gaps[3] must be apart from the other gaps"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              GappedTerrain(flat, {{0, 1}, {1, 2}});
            }).find("apart"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              GappedTerrain(steps, {{-1, 5}});
            }).find("narrower than the terrain"),
            std::string::npos);
}

TEST(MixedTerrain, TheSameSeedGivesTheSameGroundAndOthersDiffer) {
  MixedTerrainShape s;
  s.length = 30;
  s.seed = 4;
  const GappedTerrain a = mixed_terrain(s), b = mixed_terrain(s);
  ASSERT_EQ(a.profile()->size(), b.profile()->size());
  for (std::size_t i = 0; i < a.profile()->size(); ++i) {
    EXPECT_EQ((*a.profile())[i].x, (*b.profile())[i].x);
    EXPECT_EQ((*a.profile())[i].h, (*b.profile())[i].h);
  }
  EXPECT_EQ(a.origin(), b.origin());
  EXPECT_EQ(a.origin()["kind"], "mixed");
  EXPECT_EQ(a.origin()["seed"], 4);
  s.seed = 5;
  const GappedTerrain c = mixed_terrain(s);
  bool differs = c.profile()->size() != a.profile()->size();
  for (double x = 0; x < 30 && !differs; x += 0.01) differs = a.height(x) != c.height(x);
  EXPECT_TRUE(differs);
  // The run-up is level at 0; 30 segments of 5 kinds hold gaps, slopes and stairs.
  for (double x = 0; x < 1; x += 0.05) EXPECT_EQ(a.height(x), 0.0);
  EXPECT_FALSE(a.gaps()->empty());
  bool sloped = false;
  const auto& v = *a.profile();
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    sloped = sloped || (v[i + 1].x > v[i].x && v[i + 1].h != v[i].h);
  EXPECT_TRUE(sloped);
  for (const GapInterval& g : *a.gaps()) {
    EXPECT_GE(g.end - g.begin, s.max_gap / 2 - 1e-12);
    EXPECT_LE(g.end - g.begin, s.max_gap + 1e-12);
  }
}

TEST(GappedTerrain, HolesCutInAGappedTerrainKeepItsOwn) {
  MixedTerrainShape shape;
  shape.length = 30;
  auto mixed = std::make_shared<GappedTerrain>(mixed_terrain(shape));
  ASSERT_FALSE(mixed->gaps()->empty());
  const GapInterval first = mixed->gaps()->front();
  // A new gap in the level run-up (the first metre): both are gaps of the result, sorted.
  const GappedTerrain more(mixed, {{0.2, 0.4}});
  ASSERT_EQ(more.gaps()->size(), mixed->gaps()->size() + 1);
  EXPECT_EQ(more.gaps()->front().begin, 0.2);
  EXPECT_EQ((*more.gaps())[1].begin, first.begin);
  EXPECT_EQ(gap_at(more, 0.5 * (first.begin + first.end)), &(*more.gaps())[1]);
  EXPECT_DOUBLE_EQ(more.height(0.3), -kGapDepth);
  EXPECT_DOUBLE_EQ(more.height(0.5 * (first.begin + first.end)),
                   mixed->height(0.5 * (first.begin + first.end)));
  EXPECT_NE(error_of([&] {
              GappedTerrain(mixed, {{first.end, first.end + 0.1}});
            }).find("gaps[1] must be apart from the terrain's own gaps"),
            std::string::npos);
}

TEST(MixedTerrain, RefusesBadShapes) {
  auto with = [](auto change) {
    MixedTerrainShape s;
    change(s);
    return error_of([&] { mixed_terrain(s); });
  };
  EXPECT_NE(with([](auto& s) { s.length = 0; }).find("length"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.segment = kNaN; }).find("segment"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.max_slope = M_PI / 2; }).find("max_slope"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.max_gap = 0.6; }).find("max_gap"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.stair_run = 2; }).find("stair_run"), std::string::npos);
  EXPECT_NE(with([](auto& s) {
              s.length = 1e5;
              s.stair_run = 1e-3;
            }).find("stair_run must be at least length / 1e6"),
            std::string::npos);
  EXPECT_NE(with([](auto& s) { s.max_height = -1; }).find("max_height"), std::string::npos);
  EXPECT_NE(with([](auto& s) { s.stair_rise = INFINITY; }).find("stair_rise"), std::string::npos);
}

}  // namespace
}  // namespace hoplab
