// hop.legsim from Lua: a short run against its SLIPic reference, planned runs, bad input.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using LegSimBindingTest = LuaTest;

TEST_F(LegSimBindingTest, OneHopFollowsSlipicAndReportsTheImpact) {
  Results r = results(R"(
    local alpha = hop.slipic{}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local run = hop.legsim{trace_dt = 0}:run{y = 0.5, vx = 2.5, alpha = alpha, steps = 1}
    local slipic = hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = alpha}
    local tr = run.trace
    local cx, cy = tr:column("cog_x"), tr:column("cog_y")
    local rx, ry = tr:column("cog_ref_x"), tr:column("cog_ref_y")
    local phase, spring = tr:column("phase"), tr:column("E_spring")
    local worst, first_stance_spring = 0, nil
    for i = 1, #cx do
      if rx[i] == rx[i] then
        worst = math.max(worst, math.sqrt((cx[i] - rx[i])^2 + (cy[i] - ry[i])^2))
      end
      if phase[i] == 1 and not first_stance_spring then first_stance_spring = spring[i] end
    end
    local h = run.hops[1]
    return {ok = run.ok, hops = #run.hops, worst = worst, dy = h.y - slipic.y,
            loss = h.loss, slipic_loss = slipic.loss, alpha = h.alpha, planned = alpha,
            spring = first_stance_spring, ode_steps = run.ode_steps})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_EQ(r.num("hops"), 1);
  EXPECT_LT(r.num("worst"), 2e-3);
  EXPECT_LT(std::abs(r.num("dy")), 2e-3);
  EXPECT_NEAR(r.num("loss"), r.num("slipic_loss"), 0.02 * r.num("slipic_loss"));
  EXPECT_EQ(r.num("alpha"), r.num("planned"));
  // Right after the impact the virtual spring holds the loss (pre-compression, eq. 16-17), to
  // within the one ODE step of compression since touchdown (about 1 %).
  EXPECT_NEAR(r.num("spring"), r.num("loss"), 0.03 * r.num("loss"));
  EXPECT_EQ(r.str("ode_steps").find('.'), std::string::npos);  // a count prints as an integer
}

TEST_F(LegSimBindingTest, TheSimulatedLegIsAModelForTheAnalysis) {
  Results r = results(R"(
    local leg = hop.legsim{}:model()
    local slipic = hop.slipic{}
    local E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5^2
    local a = leg:apex_map{y = 0.5, alpha = hop.deg(18.5), E = E}
    local b = slipic:apex_map{y = 0.5, alpha = hop.deg(18.5), E = E}
    local p = leg:periodic_alpha{y = 0.5, vx = 2.5, alpha_min = hop.deg(16),
                                 alpha_max = hop.deg(21), n = 6}
    return {dy = a.y - b.y, alpha = hop.todeg(p.alpha), name = tostring(leg)})");
  EXPECT_LT(std::abs(r.num("dy")), 2e-3);
  EXPECT_NEAR(r.num("alpha"), 18.52, 0.3);
  EXPECT_EQ(r.str("name").rfind("hop.LegSimModel(", 0), 0u);
}

TEST_F(LegSimBindingTest, TheSimulationsTerrainIsItsModelsDefault) {
  Results r = results(R"(
    local model = hop.legsim{terrain = 0.1}:model()
    local step = model:step{y = 0.6, vx = 2.5, alpha = hop.deg(18.5)}
    return {ok = step.ok, foot_y = step.touchdown.foot_y})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_NEAR(r.num("foot_y"), 0.1, 1e-3);
}

TEST_F(LegSimBindingTest, FailuresAreResultsAndBadInputIsAnError) {
  EXPECT_EQ(eval("local r = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, terrain = -1000} "
                 "return tostring(r.ok) .. ' ' .. r.failure"),
            "false no_touchdown");
  EXPECT_EQ(error_of("hop.legsim{dt = 0}"), "test:1: hop.legsim: dt must be in (0, 0.01], got 0");
  EXPECT_NE(error_of("hop.legsim{dt = 0.05}").find("hop.legsim: dt must be"), std::string::npos);
  EXPECT_NE(error_of("hop.legsim{l0 = 0.5}").find("hop.legsim: l0 must be"), std::string::npos);
  EXPECT_EQ(error_of("hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, steps = 0}"),
            "test:1: legsim:run: steps must be a whole number in [1, 1e6], got 0");
  EXPECT_EQ(error_of("hop.knee_torque{hop = 1}"),
            "test:1: hop.knee_torque: trace must be given (a sim:run trace), got nil");
}

}  // namespace
}  // namespace hoplab::lua
