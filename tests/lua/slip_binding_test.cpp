// hop.slip from Lua: results checked against closed-form flight and energy conservation, the
// result shapes of each method, and bad input naming the parameter.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using SlipBindingTest = LuaTest;

TEST_F(SlipBindingTest, StepConservesEnergyAndTouchesDownWhereFlightSays) {
  // Free fall from the apex to y_td = l0 cos(alpha): t = sqrt(2 (y - y_td) / g), computed here.
  Results r = results(R"(
    local m, g, l0 = 5.4, 9.81, 0.3
    local s = hop.slip{m = m, k = 4000, l0 = l0, g = g}
    local alpha, y, vx = hop.deg(24.3), 0.5, 2.5
    local r = s:step{y = y, vx = vx, alpha = alpha}
    local t_fall = math.sqrt(2 * (y - l0 * math.cos(alpha)) / g)
    local td = r.touchdown
    local E0 = m * g * y + 0.5 * m * vx * vx
    return {ok = r.ok, t_err = td.t - t_fall, x_err = td.x - vx * t_fall,
            vy_err = td.vy + g * t_fall, foot_err = td.foot_x - td.x - l0 * math.sin(alpha),
            foot_y = td.foot_y, drift = (r.E - E0) / E0, stance = r.stance_time,
            l0_stance = r.l0_stance, dl = r.dl})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_LT(std::abs(r.num("t_err")), 1e-12);
  EXPECT_LT(std::abs(r.num("x_err")), 1e-12);
  EXPECT_LT(std::abs(r.num("vy_err")), 1e-12);
  EXPECT_LT(std::abs(r.num("foot_err")), 1e-12);
  EXPECT_LT(std::abs(r.num("foot_y")), 1e-12);
  EXPECT_LT(std::abs(r.num("drift")), 1e-9);
  EXPECT_GT(r.num("stance"), 0);
  EXPECT_EQ(r.num("l0_stance"), 0.3);
  EXPECT_EQ(r.num("dl"), 0);
}

// The event tables are built when first read (step_events.hpp): they must read as plain fields,
// by index, by traversal and in printing, and hold the touchdown geometry (the foot on the
// ground at l0 from the CoG, at alpha from the vertical).
TEST_F(SlipBindingTest, TouchdownAndLiftoffReadAsPlainFields) {
  Results r = results(R"(
    local s = hop.slip{}
    local alpha = hop.deg(24.3)
    local r = s:step{y = 0.5, vx = 2.5, alpha = alpha}
    local keys = {}
    for k in pairs(r) do keys[k] = true end
    local td = r.touchdown
    return {listed = keys.touchdown and keys.liftoff or false, same = rawequal(td, r.touchdown),
            dx = td.x - td.foot_x + 0.3 * math.sin(alpha), dy = td.y - 0.3 * math.cos(alpha),
            foot_y = td.foot_y, after = r.liftoff.t > td.t, raw = rawget(r, "liftoff") ~= nil}
  )");
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.text["listed"], "true");
  EXPECT_EQ(r.text["same"], "true");
  EXPECT_NEAR(r.num("dx"), 0, 1e-12);
  EXPECT_NEAR(r.num("dy"), 0, 1e-12);
  EXPECT_NEAR(r.num("foot_y"), 0, 1e-12);
  EXPECT_EQ(r.text["after"], "true");
  EXPECT_EQ(r.text["raw"], "true");  // built and kept by the traversal
}

TEST_F(SlipBindingTest, TrajectoryIsOneRunResultWithItsTraceAndHops) {
  Results r = results(R"(
    local s = hop.slip{}
    local calls, alpha = 0, s:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local run = s:trajectory{y = 0.5, vx = 2.5, steps = 3, dt = 1e-3,
                             alpha = function(i, apex) calls = calls + 1 return alpha end}
    local E = run.trace:column("E_total")
    local worst = 0
    for i = 1, #E do worst = math.max(worst, math.abs(E[i] - E[1]) / E[1]) end
    local stance = 0
    for _, p in ipairs(run.trace:column("phase")) do stance = stance + p end
    return {ok = run.ok, hops = #run.hops, calls = calls, drift = worst, stance = stance,
            hop3 = run.hops[3].hop, alpha3 = run.hops[3].alpha, alpha = alpha,
            failure = tostring(run.failure), printed = tostring(run)})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_EQ(r.num("hops"), 3);
  EXPECT_EQ(r.num("calls"), 3);
  EXPECT_LT(r.num("drift"), 1e-9);
  EXPECT_GT(r.num("stance"), 0);
  EXPECT_EQ(r.str("hop3"), "3");  // an integer
  EXPECT_EQ(r.num("alpha3"), r.num("alpha"));
  EXPECT_EQ(r.str("failure"), "nil");
  EXPECT_NE(r.str("printed").find("hop.Run: ok, 3 hops"), std::string::npos);
}

TEST_F(SlipBindingTest, FixedPointsReturnToThemselves) {
  Results r = results(R"(
    local s = hop.slip{}
    local E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5^2
    local points = s:fixed_points{alpha = hop.deg(26), E = E}
    local worst, consistent = 0, true
    for _, p in ipairs(points) do
      local next = s:apex_map{y = p.y, alpha = hop.deg(26), E = E}
      worst = math.max(worst, math.abs(next.y - p.y))
      consistent = consistent and p.stable == (math.abs(p.slope) < 1)
    end
    local pa = s:periodic_alpha{y = 0.5, vx = 2.5}
    local next = s:apex_map{y = 0.5, alpha = pa.alpha, E = E}
    return {points = #points, worst = worst, consistent = consistent, periodic_ok = pa.ok,
            periodic_miss = next.y - 0.5, solutions = #pa.solutions})");
  EXPECT_GT(r.num("points"), 0);
  EXPECT_LT(r.num("worst"), 1e-8);
  EXPECT_TRUE(r.flag("consistent"));
  EXPECT_TRUE(r.flag("periodic_ok"));
  EXPECT_LT(std::abs(r.num("periodic_miss")), 1e-8);
  EXPECT_GE(r.num("solutions"), 1);
}

TEST_F(SlipBindingTest, StabilityMapRowsAreFixedPointsAndWorkerCountDoesNotMatter) {
  Results r = results(R"(
    local s = hop.slip{}
    local spec = {alpha_min = hop.deg(22), alpha_max = hop.deg(28), n_alpha = 3, k_min = 3000,
                  k_max = 5000, n_k = 3, E = 35, y_min = 0.26, y_max = 0.64, n = 60}
    spec.workers = 1
    local one = s:stability_map(spec)
    spec.workers = 2
    local two = s:stability_map(spec)
    local differ = 0
    for _, name in ipairs(one:columns()) do
      local a, b = one:column(name), two:column(name)
      for i = 1, #a do
        if not (a[i] == b[i] or (a[i] ~= a[i] and b[i] ~= b[i])) then differ = differ + 1 end
      end
    end
    -- every fixed point maps onto itself with its own cell's alpha and k
    local worst, checked = 0, 0
    for i = 1, #one do
      local row = one:row(i)
      if row.y == row.y then
        local next = s:apex_map{y = row.y, alpha = row.alpha, k = row.k, E = row.E}
        worst, checked = math.max(worst, math.abs(next.y - row.y)), checked + 1
      end
    end
    return {rows_one = #one, rows_two = #two, differ = differ, worst = worst, checked = checked,
            n_fixed = one:row(1).n_fixed})");
  EXPECT_EQ(r.num("rows_one"), r.num("rows_two"));
  EXPECT_GE(r.num("rows_one"), 9);
  EXPECT_EQ(r.num("differ"), 0);
  EXPECT_GE(r.num("checked"), 5);
  EXPECT_LT(r.num("worst"), 1e-8);
  EXPECT_EQ(r.str("n_fixed").find('.'), std::string::npos);  // a count prints as an integer
  EXPECT_EQ(error_of("hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.4, k_min = 1, "
                     "k_max = 2, E = 35, y_min = 0.3, y_max = 0.5, workers = 0}"),
            "test:1: slip:stability_map: workers must be a whole number in [1, 1024], got 0");
}

TEST_F(SlipBindingTest, PhysicalFailuresAreResults) {
  EXPECT_EQ(eval("local r = hop.slip{}:step{y = 0.2, vx = 2.5, alpha = 0.5} "
                 "return tostring(r.ok) .. ' ' .. r.failure"),
            "false apex_below_touchdown");
  EXPECT_EQ(eval("local r = hop.slip{k = 50}:step{y = 0.5, vx = 1, alpha = 0.2} "
                 "return tostring(r.ok) .. ' ' .. r.failure"),
            "false fall");
  EXPECT_EQ(eval("local r = hop.slip{}:step{y = 0.5, vx = 0.3, alpha = 0.6} "
                 "return tostring(r.ok) .. ' ' .. r.failure"),
            "false reversal");
  Results r = results(
      "local p = hop.slip{}:apex_map{y = 0.5, alpha = 0.05, E = 60} "
      "return {ok = p.ok, failure = p.failure, reason = p.reason}");
  EXPECT_FALSE(r.flag("ok"));
  EXPECT_EQ(r.str("failure"), "no_apex");
  EXPECT_EQ(r.str("reason"), "lift-off with a downward velocity: there is no next apex");
  Results none = results(
      "local p = hop.slip{}:periodic_alpha{y = 0.5, vx = 2.5, "
      "alpha_min = 0.01, alpha_max = 0.02} "
      "return {ok = p.ok, failure = p.failure, reason = p.reason}");
  EXPECT_FALSE(none.flag("ok"));
  EXPECT_EQ(none.str("failure"), "no_solution");
  EXPECT_EQ(none.str("reason"), "no periodic alpha in [0.01, 0.02] rad ([0.572958, 1.14592] deg)");
}

TEST_F(SlipBindingTest, BadInputNamesTheParameter) {
  EXPECT_EQ(error_of("hop.slip{k = -5}"), "test:1: hop.slip: k must be > 0, got -5");
  EXPECT_EQ(error_of("hop.slip{l0 = 0/0}"), "test:1: hop.slip: l0 must be finite and > 0, got nan");
  EXPECT_EQ(error_of("hop.slip{spring = 'cubic'}"),
            "test:1: hop.slip: spring must be one of \"linear\", \"rectified\", got \"cubic\"");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 2}"),
            "test:1: slip:step: alpha must be in (-pi/2, pi/2), got 2");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 0.5, vx = 2.5}"),
            "test:1: slip:step: alpha must be given (a number, rad), got nil");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 1/0, vx = 2.5, alpha = 0.3}"),
            "test:1: slip:step: y must be finite, got inf");
  EXPECT_NE(error_of("hop.slip{}:apex_map{y = 0.5, alpha = 0.3, E = 1}")
                .find("slip:apex_map: E must be >= m g y = 26.487"),
            std::string::npos);
  EXPECT_NE(error_of("hop.slip{}:apex_map{y = 0.1, alpha = 0.3, E = 50}")
                .find("slip:apex_map: y must be above the touchdown height"),
            std::string::npos);
  // The parameter the user gave, not the one derived from it (y_max = E / (m g)).
  EXPECT_NE(error_of("hop.slip{}:fixed_points{alpha = 0.3, E = 0}")
                .find("slip:fixed_points: E must be > m g y_min = "),
            std::string::npos);
  EXPECT_EQ(error_of("hop.slip{}:apex_map(0.5, {alpha = 0.3, E = 40})"),
            "test:1: slip:apex_map: argument #2 must be a table of options, got 0.5");
  EXPECT_EQ(error_of("hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 'steep'}"),
            "test:1: slip:trajectory: alpha must be a number (rad) or a function(hop, apex) "
            "returning one, got \"steep\"");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.3, terrain = 'rocky'}"),
            "test:1: slip:step: terrain must be a number (flat ground height), a hop.Terrain or "
            "a function h(x), got \"rocky\"");
  EXPECT_NE(error_of("hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.3, terrain = function() end}")
                .find("test:1: slip:step: terrain must be a function returning a number (height "
                      "in m), got nil at x = "),
            std::string::npos);
  EXPECT_EQ(error_of("local s = hop.slip{} s.step(hop.leg{}, {})"),
            "test:1: slip:step: self must be a hopping model, got hop.Leg");
  EXPECT_EQ(error_of("local s = hop.slip{} s.step(io.stdout, {})"),
            "test:1: slip:step: self must be a hopping model, got FILE*");
}

TEST_F(SlipBindingTest, LuaTerrainFunctionIsUsed) {
  // Ground raised by 0.05 m everywhere: touchdown 0.05 m higher, as with terrain = 0.05.
  Results r = results(R"(
    local s = hop.slip{}
    local a = s:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = function(x) return 0.05 end}
    local b = s:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = 0.05}
    return {dtd = a.touchdown.y - b.touchdown.y, dy = a.y - b.y, td = b.touchdown.foot_y})");
  EXPECT_LT(std::abs(r.num("dtd")), 1e-12);
  EXPECT_LT(std::abs(r.num("dy")), 1e-9);
  EXPECT_NEAR(r.num("td"), 0.05, 1e-12);
}

TEST_F(SlipBindingTest, TheConstructorsTerrainIsTheDefaultOfEveryCall) {
  Results r = results(R"(
    local raised = hop.slip{terrain = 0.05}
    local a = raised:step{y = 0.5, vx = 2.5, alpha = 0.4}
    local b = hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = 0.05}
    local c = raised:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = 0}
    return {a = a.touchdown.foot_y, b = b.touchdown.foot_y, c = c.touchdown.foot_y})");
  EXPECT_NEAR(r.num("a"), 0.05, 1e-12);
  EXPECT_EQ(r.num("a"), r.num("b"));
  EXPECT_NEAR(r.num("c"), 0.0, 1e-12);
}

}  // namespace
}  // namespace hoplab::lua

namespace hoplab::lua {
namespace {

// The sidecar records what made the data: the call and its inputs, and parameters= given.
TEST_F(SlipBindingTest, SidecarsCarryTheCallThatMadeTheTrace) {
  const std::string path = std::filesystem::temp_directory_path() / "hoplab-sidecar-test.csv";
  ASSERT_EQ(eval("local run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 2, "
                 "terrain = hop.terrain.steps{{x = 0, h = 0}, {x = 5, h = 0.01}}} "
                 "return run.trace:csv('" +
                 path + "', {parameters = {seed = 7}})"),
            path);
  std::ifstream in(path + ".json");
  const nlohmann::json sidecar = nlohmann::json::parse(in);
  EXPECT_EQ(sidecar["call"]["function"], "slip:trajectory");
  EXPECT_EQ(sidecar["call"]["inputs"]["y"], 0.5);
  EXPECT_EQ(sidecar["call"]["inputs"]["steps"], 2);
  // The terrain by its profile, not only its class name (issue 24: provenance).
  const nlohmann::json terrain = sidecar["call"]["inputs"]["terrain"];
  EXPECT_EQ(terrain["object"], "hop.Terrain");
  EXPECT_EQ(terrain["terrain"]["polyline"],
            nlohmann::json::parse("[[0.0, 0.0], [5.0, 0.0], [5.0, 0.01]]"));
  EXPECT_EQ(sidecar["parameters"]["seed"], 7);
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".json");
}

// CRC-32 (IEEE 802.3, reflected 0xEDB88320), bit by bit: the check of the CSV file's hash.
std::uint32_t bitwise_crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// Issue 24: a sidecar recorded a terrain by its vertices only, not by how it was made (the
// kind and the parameters that make it again: seed, length, width, max_height; a CSV's file
// and its hash).
TEST_F(SlipBindingTest, SidecarsSayHowTheTerrainWasMade) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hoplab-origin-test";
  std::filesystem::create_directories(dir);
  const std::string ground = (dir / "ground.csv").string();
  const std::string text = "x,h\n0,0\n1.5,0\n1.5,0.02\n";
  std::ofstream(ground) << text;
  const std::string out = (dir / "run.csv").string();
  ASSERT_EQ(eval("local s = hop.slip{} "
                 "local r = s:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 1, terrain = "
                 "hop.terrain.random_steps{seed = 7, length = 3, width = 0.5, max_height = 0.02}} "
                 "r.trace:csv('" +
                 out +
                 "') "
                 "r = s:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 1, terrain = "
                 "hop.terrain.from_csv('" +
                 ground +
                 "')} "
                 "return r.trace:csv('" +
                 out + "2')"),
            out + "2");
  nlohmann::json random = nlohmann::json::parse(std::ifstream(out + ".json"));
  const nlohmann::json origin = random["call"]["inputs"]["terrain"]["origin"];
  EXPECT_EQ(origin["kind"], "random_steps");
  EXPECT_EQ(origin["seed"], 7);
  EXPECT_EQ(origin["length"], 3);
  EXPECT_EQ(origin["width"], 0.5);
  EXPECT_EQ(origin["max_height"], 0.02);
  nlohmann::json csv = nlohmann::json::parse(std::ifstream(out + "2.json"));
  const nlohmann::json file = csv["call"]["inputs"]["terrain"]["origin"];
  EXPECT_EQ(file["kind"], "csv");
  EXPECT_EQ(file["file"], ground);
  EXPECT_EQ(file["bytes"], text.size());
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(bitwise_crc32(text)));
  EXPECT_EQ(file["crc32"], hex);
  std::filesystem::remove_all(dir);
}

// Issue 24: apex_map refused a list of heights, so a user looped by hand to plot the map.
TEST_F(SlipBindingTest, ApexMapOverAListOfHeightsIsATraceOfTheSingleMaps) {
  EXPECT_EQ(eval(R"(
local s = hop.slip{}
local a = hop.deg(24)
local heights = {0.3, 0.45, 0.6}
local map = s:apex_map{y = heights, alpha = a, E = 43.4}
assert(#map == 3 and table.concat(map:columns(), ",") == "y,y_next,vx_next,ok")
for i, y in ipairs(heights) do
  local one, row = s:apex_map{y = y, alpha = a, E = 43.4}, map:row(i)
  assert(row.y == y and row.y_next == one.y and row.vx_next == one.vx and row.ok == 1, i)
end
return math.type(map:row(1).ok) == "integer"
)"),
            "true");
}

}  // namespace
}  // namespace hoplab::lua
