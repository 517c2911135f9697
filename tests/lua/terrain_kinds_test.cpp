// hop.terrain.polyline, slope, stairs, gaps and mixed from Lua: heights worked out by hand, the
// foothold-aware planner never stepping in or near a gap, a touchdown in a gap as the failure
// in_gap (SLIP and the ODE leg), and every new option's bad input named.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

class TerrainKindsTest : public LuaTest {};

TEST_F(TerrainKindsTest, HeightsOfTheNewTerrains) {
  Results r = results(R"(
    local slope = hop.terrain.slope{angle = 0.1, start = 1, length = 2, h = 0.05}
    local stairs = hop.terrain.stairs{rise = 0.04, run = 0.5, count = 3, start = 1,
                                      direction = "up_down"}
    local poly = hop.terrain.polyline{points = {{0, 0}, {1, 0.1}, {1, 0.05}}, gaps = {{2, 2.5}}}
    local g = hop.terrain.gaps{gaps = {{1, 1.2}}, terrain = stairs}
    return {slope = slope:height(1.5), top = stairs:height(2.2), landing = stairs:height(2.4),
            down = stairs:height(2.7), back = stairs:height(5), poly = poly:height(0.5),
            hole = poly:height(2.2), after = poly:height(3), in_stairs = g:height(1.1),
            gaps = #g:gaps(), gap_end = g:gaps()[1][2], text = tostring(g),
            mixed_gaps = #hop.terrain.mixed{seed = 2, length = 20}:gaps()})");
  EXPECT_NEAR(r.num("slope"), 0.05 + 0.5 * std::tan(0.1), 1e-15);
  // Risers up at 1, 1.5 and 2; the top (the landing, one run) from 2 to 2.5; down from 2.5.
  EXPECT_NEAR(r.num("top"), 0.12, 1e-15);
  EXPECT_NEAR(r.num("landing"), 0.12, 1e-15);
  EXPECT_NEAR(r.num("down"), 0.08, 1e-15);
  EXPECT_NEAR(r.num("back"), 0.0, 1e-15);
  EXPECT_NEAR(r.num("poly"), 0.05, 1e-15);
  EXPECT_NEAR(r.num("hole"), 0.05 - 2.0, 1e-15);  // 2 m below the edges
  EXPECT_NEAR(r.num("after"), 0.05, 1e-15);
  EXPECT_NEAR(r.num("in_stairs"), 0.0 - 2.0, 1e-15);  // 2 m below the lower edge (h = 0 at 1)
  EXPECT_EQ(r.num("gaps"), 1);
  EXPECT_EQ(r.num("gap_end"), 1.2);
  EXPECT_NE(r.str("text").find("1 gap"), std::string::npos) << r.str("text");
  EXPECT_GT(r.num("mixed_gaps"), 0);
}

TEST_F(TerrainKindsTest, TheFootholdAwarePlannerNeverStepsInOrNearAGap) {
  // A 4 cm gap centred on each of the plain planner's first four footholds on level ground:
  // every hop of the foothold-aware plan (margin 2 cm) lands at least the margin from every gap
  // edge, none in a gap, while the plain plan's first hop lands in one.
  Results r = results(R"(
    local m = hop.slipic{}
    local plain = hop.deadbeat{model = m}
    local apex, gaps = {x = 0, y = 0.5, vx = 2.5}, {}
    for i = 1, 4 do
      local p = plain:plan{apex = apex, target = {y = 0.5, vx = 2.5}}
      local s = m:step{x = apex.x, y = apex.y, vx = apex.vx, alpha = p.alpha, dE = p.dE}
      gaps[i] = {s.touchdown.foot_x - 0.02, s.touchdown.foot_x + 0.02}
      apex = {x = s.x, y = s.y, vx = s.vx}
    end
    local t = hop.terrain.gaps{gaps = gaps}
    local planner = hop.deadbeat{model = m, foothold_margin = 0.02, vx_tolerance = 0.4}
    local nearest, hops = math.huge, 0
    apex = {x = 0, y = 0.5, vx = 2.5}
    for i = 1, 4 do
      local p = planner:plan{apex = apex, target = {y = 0.5, vx = 2.5}, terrain = t}
      local s = m:step{x = apex.x, y = apex.y, vx = apex.vx, alpha = p.alpha, dE = p.dE,
                       terrain = t}
      if not s.ok then return {failure = s.failure, hops = hops, nearest = nearest} end
      local f = s.touchdown.foot_x
      for _, g in ipairs(gaps) do
        local d = (f >= g[1] and f <= g[2]) and 0 or math.min(math.abs(f - g[1]), math.abs(f - g[2]))
        nearest = math.min(nearest, d)
      end
      hops = hops + 1
      apex = {x = s.x, y = s.y, vx = s.vx}
    end
    local p = plain:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}}
    local first = m:step{y = 0.5, vx = 2.5, alpha = p.alpha, dE = p.dE, terrain = t}
    return {failure = "none", hops = hops, nearest = nearest, plain = first.failure})");
  EXPECT_EQ(r.str("failure"), "none");
  EXPECT_EQ(r.num("hops"), 4);
  EXPECT_GE(r.num("nearest"), 0.02 - 1e-9);
  EXPECT_EQ(r.str("plain"), "in_gap");
}

TEST_F(TerrainKindsTest, ATouchdownInAGapIsAFailureOfTheOdeLegToo) {
  Results r = results(R"(
    local t = hop.terrain.gaps{gaps = {{0.05, 2}}}
    local run = hop.legsim{terrain = t}:run{y = 0.5, vx = 2.0, alpha = 0.3, steps = 1}
    return {ok = run.ok, failure = run.failure, reason = run.reason or run.detail or ""})");
  EXPECT_FALSE(r.flag("ok"));
  EXPECT_EQ(r.str("failure"), "in_gap");
}

TEST_F(TerrainKindsTest, TheOdeLegsFootLandsOnTheSlopesSurface) {
  // The foot is a sphere of radius r on the profile lowered by r: on a slope of angle a its
  // centre, the foot point, touches at r (1 / cos a - 1) above the slope's height under it.
  Results r = results(R"(
    local a = hop.deg(4)
    local t = hop.terrain.slope{angle = a, start = 0.3, length = 5}
    local run = hop.legsim{terrain = t}:run{y = 0.5, vx = 2.5, steps = 2,
                                            planner = hop.deadbeat{model = hop.slipic{}}}
    local out = {ok = run.ok, expected = 1e-3 * (1 / math.cos(a) - 1)}
    for i, h in ipairs(run.hops) do
      out["above" .. i] = h.touchdown.foot_y - t:height(h.touchdown.foot_x)
      out["on_slope" .. i] = h.touchdown.foot_x > 0.3
    end
    return out)");
  EXPECT_TRUE(r.flag("ok"));
  for (const char* i : {"1", "2"}) {
    EXPECT_TRUE(r.flag(std::string("on_slope") + i));
    EXPECT_NEAR(r.num(std::string("above") + i), r.num("expected"), 1e-7) << "hop " << i;
  }
}

TEST_F(TerrainKindsTest, ASidecarSaysHowTheMixedTerrainWasMade) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "hoplab-mixed-origin-test";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "run.csv").string();
  ASSERT_EQ(eval("return hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 1, "
                 "terrain = hop.terrain.mixed{seed = 9, length = 6, max_gap = 0.1}}.trace:csv('" +
                 out + "')"),
            out);
  const nlohmann::json sidecar = nlohmann::json::parse(std::ifstream(out + ".json"));
  const nlohmann::json origin = sidecar["call"]["inputs"]["terrain"]["origin"];
  EXPECT_EQ(origin["kind"], "mixed");
  EXPECT_EQ(origin["seed"], 9);
  EXPECT_EQ(origin["length"], 6);
  EXPECT_EQ(origin["max_gap"], 0.1);
  EXPECT_EQ(origin["segment"], 1);
  std::filesystem::remove_all(dir);
}

TEST_F(TerrainKindsTest, BadInputNamesTheFunctionOptionRuleAndValue) {
  auto has = [&](const std::string& chunk, const std::string& part) {
    const std::string e = error_of(chunk);
    EXPECT_NE(e.find(part), std::string::npos) << chunk << "\n  -> " << e;
  };
  has("hop.terrain.slope{angle = 1.6, length = 1}", "hop.terrain.slope: angle must be");
  has("hop.terrain.slope{angle = -math.pi / 2, length = 1}", "got -1.5");
  has("hop.terrain.slope{angle = 0 / 0, length = 1}", "angle");
  has("hop.terrain.slope{angle = 0.1, length = 0}", "hop.terrain.slope: length must be");
  has("hop.terrain.slope{angle = 0.1, length = 1, start = math.huge}", "start must be");
  has("hop.terrain.slope{angle = 0.1, length = 1, gaps = {{1, 0.5}}}",
      "hop.terrain.slope: gaps[1] must be {begin, end} with begin < end, got {1, 0.5}");
  has("hop.terrain.polyline{points = {}}", "hop.terrain.polyline: points must be");
  has("hop.terrain.polyline{points = {{0, 0}, {1}}}", "points[2] must be {x, h} (two numbers)");
  has("hop.terrain.polyline{points = {{1, 0}, {0, 1}}}", "x[2] must be >= the previous x");
  has("hop.terrain.stairs{rise = 0, run = 0.3, count = 2}", "hop.terrain.stairs: rise must be");
  has("hop.terrain.stairs{rise = 0.1, run = -1, count = 2}", "run must be");
  has("hop.terrain.stairs{rise = 0.1, run = 0.3, count = 0}", "count must be");
  has("hop.terrain.stairs{rise = 0.1, run = 0.3, count = 2, direction = 'sideways'}",
      "direction must be one of");
  has("hop.terrain.stairs{rise = 0.1, run = 0.3, count = 2, landing = 0}", "landing must be");
  has("hop.terrain.gaps{gaps = {}}", "hop.terrain.gaps: gaps must be a non-empty list");
  has("hop.terrain.gaps{gaps = {{0, 1}, {0.5, 2}}}", "gaps[2] must be apart from the other gaps");
  has("hop.terrain.gaps{gaps = {{0, 0 / 0}}}", "gaps[1] must be {begin, end}");
  has("hop.terrain.gaps{gaps = {{1, 6}}, length = 5}",
      "gaps[1] must be inside the terrain [0, length = 5] m, got {1, 6}");
  has("hop.terrain.gaps{gaps = {{-1, 20}}, terrain = hop.terrain.random_steps{length = 10, "
      "width = 0.5, max_height = 0.05}}",
      "gaps[1] must be narrower than the terrain");
  has("hop.terrain.gaps{gaps = 3}", "gaps must be a list of {begin, end}");
  has("hop.terrain.mixed{length = 0}", "hop.terrain.mixed: length must be");
  has("hop.terrain.mixed{length = 10, seed = 1.5}", "seed must be");
  has("hop.terrain.mixed{length = 10, max_slope = 2}", "max_slope must be in [0, pi/2)");
  has("hop.terrain.mixed{length = 10, max_gap = 0.8}", "max_gap must be in [0, segment / 2");
  has("hop.terrain.mixed{length = 10, stair_run = 3}", "stair_run must be");
  has("hop.terrain.mixed{length = 10, segment = -1}", "segment must be");
  has("hop.terrain.mixed{length = 10, max_height = 11}", "max_height must be");
  has("hop.terrain.mixed{length = 10, stair_rise = -0.1}", "stair_rise must be");
}

}  // namespace
}  // namespace hoplab::lua
