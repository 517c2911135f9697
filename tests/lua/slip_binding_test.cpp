// hop.slip from Lua: results checked against closed-form flight and energy conservation, and
// bad input naming the parameter.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using SlipBindingTest = LuaTest;

TEST_F(SlipBindingTest, StepConservesEnergyAndTouchesDownWhereFlightSays) {
  EXPECT_EQ(eval(R"(
    local m, g, l0, k = 5.4, 9.81, 0.3, 4000
    local s = hop.slip{m = m, k = k, l0 = l0, g = g}
    local alpha, y, vx = hop.deg(24.3), 0.5, 2.5
    local r = s:step{y = y, vx = vx, alpha = alpha}
    -- free fall from the apex to y_td = l0 cos(alpha): t = sqrt(2 (y - y_td) / g)
    local t_fall = math.sqrt(2 * (y - l0 * math.cos(alpha)) / g)
    local td = r.touchdown
    local E0 = m * g * y + 0.5 * m * vx * vx
    local E1 = m * g * r.y + 0.5 * m * r.vx * r.vx
    return r.ok and math.abs(td.t - t_fall) < 1e-12 and math.abs(td.x - vx * t_fall) < 1e-12
       and math.abs(td.vy + g * t_fall) < 1e-12 and math.abs(td.foot_x - td.x - l0 * math.sin(alpha)) < 1e-12
       and math.abs(td.foot_y) < 1e-12 and math.abs(E1 - E0) / E0 < 1e-9
       and r.stance_time > 0 and r.l0_stance == l0 and r.dl == 0)"),
            "true");
}

TEST_F(SlipBindingTest, TrajectoryEnergyColumnsAndFunctionAlpha) {
  EXPECT_EQ(eval(R"(
    local s = hop.slip{}
    local calls, alpha = 0, s:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local tr, res = s:trajectory{y = 0.5, vx = 2.5, steps = 3, dt = 1e-3,
                                 alpha = function(i, apex) calls = calls + 1 return alpha end}
    local E = tr:column("E_total")
    local worst = 0
    for i = 1, #E do worst = math.max(worst, math.abs(E[i] - E[1]) / E[1]) end
    local phase = tr:column("phase")
    local stance = 0
    for i = 1, #phase do stance = stance + phase[i] end
    return res.ok and #res.hops == 3 and calls == 3 and worst < 1e-9 and stance > 0)"),
            "true");
}

TEST_F(SlipBindingTest, FixedPointsReturnToThemselves) {
  EXPECT_EQ(eval(R"(
    local s = hop.slip{}
    local E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5^2
    local points = s:fixed_points{alpha = hop.deg(26), E = E}
    local ok = #points > 0
    for _, p in ipairs(points) do
      local y = s:apex_map(p.y, {alpha = hop.deg(26), E = E})
      ok = ok and math.abs(y - p.y) < 1e-8 and p.stable == (math.abs(p.slope) < 1)
    end
    local pa = s:periodic_alpha{y = 0.5, vx = 2.5}
    local y_next = s:apex_map(0.5, {alpha = pa.alpha, E = E})
    return ok and math.abs(y_next - 0.5) < 1e-8 and #pa.solutions >= 1)"),
            "true");
}

TEST_F(SlipBindingTest, StabilityMapRowsAreFixedPointsAndThreadCountDoesNotMatter) {
  EXPECT_EQ(eval(R"(
    local s = hop.slip{}
    local spec = {alpha_min = hop.deg(22), alpha_max = hop.deg(28), n_alpha = 3, k_min = 3000,
                  k_max = 5000, n_k = 3, E = 35, y_min = 0.26, y_max = 0.64, n = 60}
    spec.threads = 1
    local one = s:stability_map(spec)
    spec.threads = 2
    local two = s:stability_map(spec)
    local same = #one == #two and #one >= 9
    for _, name in ipairs(one:columns()) do
      local a, b = one:column(name), two:column(name)
      for i = 1, #a do same = same and (a[i] == b[i] or (a[i] ~= a[i] and b[i] ~= b[i])) end
    end
    -- every fixed point maps onto itself with its own cell's alpha and k
    local ok = true
    for i = 1, #one do
      local r = one:row(i)
      if r.y == r.y then
        local y = s:apex_map(r.y, {alpha = r.alpha, k = r.k, E = r.E})
        ok = ok and math.abs(y - r.y) < 1e-8
      end
    end
    return same and ok)"),
            "true");
  EXPECT_EQ(error_of("hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.4, k_min = 1, "
                     "k_max = 2, E = 35, y_min = 0.3, y_max = 0.5, threads = -1}"),
            "test:1: slip:stability_map: threads must be a whole number >= 0 (0: every core), "
            "got -1");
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
  EXPECT_EQ(eval("return select(2, hop.slip{}:apex_map(0.5, {alpha = 0.05, E = 60}))"),
            "no_apex: lift-off with a downward velocity: there is no next apex");
}

TEST_F(SlipBindingTest, BadInputNamesTheParameter) {
  EXPECT_EQ(error_of("hop.slip{k = -5}"), "test:1: hop.slip: k must be > 0 and finite, got -5");
  EXPECT_EQ(error_of("hop.slip{l0 = 0/0}"), "test:1: hop.slip: l0 must be finite, got nan");
  EXPECT_EQ(error_of("hop.slip{spring = 'cubic'}"),
            "test:1: hop.slip: spring must be one of \"linear\", \"rectified\", got \"cubic\"");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 2}"),
            "test:1: slip:step: alpha must be in (-pi/2, pi/2), got 2");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 0.5, vx = 2.5}"),
            "test:1: slip:step: alpha must be given (a number), got nil");
  EXPECT_EQ(error_of("hop.slip{}:step{y = 1/0, vx = 2.5, alpha = 0.3}"),
            "test:1: slip:step: y must be finite, got inf");
  EXPECT_NE(error_of("hop.slip{}:apex_map(0.5, {alpha = 0.3, E = 1})")
                .find("E must be >= m g y = 26.487"),
            std::string::npos);
  EXPECT_NE(error_of("hop.slip{}:apex_map(0.1, {alpha = 0.3, E = 50})")
                .find("y must be above the touchdown height"),
            std::string::npos);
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
}

TEST_F(SlipBindingTest, LuaTerrainFunctionIsUsed) {
  // Ground raised by 0.05 m everywhere: touchdown 0.05 m higher, as with terrain = 0.05.
  EXPECT_EQ(eval(R"(
    local s = hop.slip{}
    local a = s:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = function(x) return 0.05 end}
    local b = s:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = 0.05}
    return math.abs(a.touchdown.y - b.touchdown.y) < 1e-12 and math.abs(a.y - b.y) < 1e-9)"),
            "true");
}

}  // namespace
}  // namespace hoplab::lua
