// hop.legsim from Lua: a short run against its SLIPic reference, planned runs, bad input.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using LegSimBindingTest = LuaTest;

TEST_F(LegSimBindingTest, OneHopFollowsSlipicAndReportsTheImpact) {
  EXPECT_EQ(eval(R"(
    local alpha = hop.slipic{}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local r = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = alpha, steps = 1}
    local slipic = hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = alpha}
    local tr = r.trace
    local cx, cy = tr:column("cog_x"), tr:column("cog_y")
    local rx, ry = tr:column("cog_ref_x"), tr:column("cog_ref_y")
    local worst = 0
    for i = 1, #cx do worst = math.max(worst, math.sqrt((cx[i] - rx[i])^2 + (cy[i] - ry[i])^2)) end
    local h = r.hops[1]
    return r.ok and #r.hops == 1 and worst < 2e-3 and math.abs(h.y - slipic.y) < 2e-3
       and math.abs(h.loss - slipic.loss) / slipic.loss < 0.02 and h.alpha == alpha
       and math.abs(0.5 * 4000 * h.dl^2 - h.loss) < 1e-9)"),
            "true");
}

TEST_F(LegSimBindingTest, TheSimulatedLegIsAModelForTheAnalysis) {
  EXPECT_EQ(eval(R"(
    local leg = hop.legsim{}:model()
    local slipic = hop.slipic{}
    local E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5^2
    local a = leg:apex_map(0.5, {alpha = hop.deg(18.5), E = E})
    local b = slipic:apex_map(0.5, {alpha = hop.deg(18.5), E = E})
    local p = leg:periodic_alpha{y = 0.5, vx = 2.5, alpha_min = hop.deg(16),
                                 alpha_max = hop.deg(21), n = 6}
    return math.abs(a - b) < 2e-3 and math.abs(hop.todeg(p.alpha) - 18.52) < 0.3
       and tostring(leg):find("hop.legsim") ~= nil)"),
            "true");
}

TEST_F(LegSimBindingTest, FailuresAreResultsAndBadInputIsAnError) {
  EXPECT_EQ(eval("local r = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, terrain = -1000} "
                 "return tostring(r.ok) .. ' ' .. r.failure"),
            "false no_touchdown");
  EXPECT_EQ(error_of("hop.legsim{dt = 0}"), "test:1: hop.legsim: dt must be in (0, 0.01], got 0");
  EXPECT_NE(error_of("hop.legsim{dt = 0.05}").find("hop.legsim: dt must be"), std::string::npos);
  EXPECT_NE(error_of("hop.legsim{l0 = 0.5}").find("hop.legsim: l0 must be"), std::string::npos);
  EXPECT_EQ(error_of("hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, steps = 0}"),
            "test:1: legsim:run: steps must be a whole number in [1, 1e5], got 0");
  EXPECT_EQ(error_of("hop.knee_torque{hop = 1}"),
            "test:1: hop.knee_torque: trace must be given, got nil");
}

}  // namespace
}  // namespace hoplab::lua
