// hop.legsim from Lua: a short run against its SLIPic reference, planned runs, bad input.
#include "hoplab/core/interrupt.hpp"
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
  EXPECT_EQ(error_of("hop.legsim{dt = 0}"),
            "test:1: hop.legsim: dt must be in [1e-6, 0.01] s, got 0");
  EXPECT_EQ(error_of("hop.legsim{g = 1e300}"),
            "test:1: hop.legsim: g must be in (0, 1000] m/s^2 (the ODE leg), got 1e+300");
  EXPECT_EQ(error_of("hop.legsim{leg = hop.leg{thigh = {inertia = 1e308}}}"),
            "test:1: hop.legsim: thigh.inertia must be in [0, 1e4] kg m^2 (the ODE leg), got "
            "1e+308");
  EXPECT_NE(error_of("hop.legsim{flight_bandwidth = 1e308}").find("flight_bandwidth must be in"),
            std::string::npos);
  EXPECT_NE(error_of("hop.legsim{dt = 0.05}").find("hop.legsim: dt must be"), std::string::npos);
  EXPECT_NE(error_of("hop.legsim{l0 = 0.5}").find("hop.legsim: l0 must be"), std::string::npos);
  EXPECT_EQ(error_of("hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, steps = 0}"),
            "test:1: legsim:run: steps must be a whole number in [1, 1e5], got 0");
  EXPECT_EQ(error_of("hop.knee_torque{hop = 1}"),
            "test:1: hop.knee_torque: trace must be given, got nil");
}

TEST_F(LegSimBindingTest, TheModelOfASimulationStandsOnItsTerrain) {
  EXPECT_EQ(eval(R"(
    local m = hop.legsim{terrain = 0.1}:model()
    local on_own = m:step{y = 0.6, vx = 2.5, alpha = 0.33}
    local on_given = m:step{y = 0.6, vx = 2.5, alpha = 0.33, terrain = 0}
    return string.format("%.4f %.4f", on_own.touchdown.foot_y, on_given.touchdown.foot_y))"),
            "0.1000 0.0000");
}

TEST_F(LegSimBindingTest, HopsReportEdgesEarlyLiftOffAndTorque) {
  EXPECT_EQ(eval(R"(
    local h = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.32}.hops[1]
    return tostring(h.edge_contact) .. " " .. tostring(h.early_liftoff) .. " " ..
           tostring(h.peak_torque > 10 and h.peak_torque < 100))"),
            "false false true");
  EXPECT_EQ(eval("local r = hop.legsim{max_torque = 20}:run{y = 0.5, vx = 2.5, alpha = 0.32} "
                 "return r.failure"),
            "torque_saturated");
  EXPECT_EQ(error_of("hop.legsim{max_torque = -1}"),
            "test:1: hop.legsim: max_torque must be > 0 and finite, got -1");
}

TEST_F(LegSimBindingTest, ARunStoppedByAnInfeasiblePlanKeepsItsHops) {
  // Hop 3 asks for an apex above the energy level: the planner has no plan for it.
  EXPECT_EQ(eval(R"(
    local model = hop.slipic{}
    local r = hop.legsim{}:run{y = 0.5, vx = 2.5, steps = 5, planner = hop.deadbeat{model = model},
                              commands = {{hop = 1, y = 0.5, vx = 2.5}, {hop = 3, y = 0.9}}}
    local done = r.hops[1].ok and r.hops[2].ok and math.abs(r.hops[2].y - 0.5) < 5e-3
    return tostring(r.ok) .. " " .. r.failure .. " " .. r.hop .. " " .. #r.hops .. " " ..
           tostring(done) .. " " .. tostring(r.hops[3].ok) .. " " ..
           tostring(r.reason:find("hop 3: planner: target.y must be <=", 1, true) == 1) .. " " ..
           tostring(#r.trace > 1000))"),
            "false infeasible 3 3 true false true true");
}

TEST_F(LegSimBindingTest, AnAlphaFunctionThatRaisesEndsTheRunAtItsHop) {
  EXPECT_EQ(eval(R"(
    local a = hop.slipic{}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local r = hop.legsim{}:run{y = 0.5, vx = 2.5, steps = 3, alpha = function(hop)
      if hop == 2 then error("no alpha for hop 2") end
      return a
    end}
    return r.failure .. " " .. r.hop .. " " .. tostring(r.hops[1].ok) .. " " ..
           tostring(r.reason:find("the alpha function raised: test:4: no alpha for hop 2", 1,
                                  true) ~= nil))"),
            "command_error 2 true true");
  EXPECT_EQ(eval("return hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = function() return 'x' end}"
                 ".reason"),
            "hop 1: the alpha function must return a number (rad), got \"x\"");
  // A fixed alpha out of range is bad input.
  EXPECT_EQ(error_of("hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 2}"),
            "test:1: legsim:run: alpha must be in (-pi/2, pi/2), got 2");
}

TEST_F(LegSimBindingTest, CtrlCKeepsTheHopsDoneInHopInterruptedRun) {
  // A C function stands in for the SIGINT handler: it sets the interrupt flag at hop 2.
  lua_register(L(), "press_ctrl_c", [](lua_State*) {
    request_interrupt();
    return 0;
  });
  const std::string message = error_of(R"(
    local a = hop.slipic{}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    hop.legsim{}:run{y = 0.5, vx = 2.5, steps = 4, alpha = function(hop)
      if hop == 3 then press_ctrl_c() end
      return a
    end})");
  clear_interrupt();
  EXPECT_EQ(message,
            "test:3: legsim:run: interrupted at hop 2; the hops done and the trace are in "
            "hop.interrupted_run");
  EXPECT_EQ(eval("local r = hop.interrupted_run return r.failure .. ' ' .. r.hop .. ' ' .. "
                 "tostring(r.hops[1].ok) .. ' ' .. tostring(#r.trace > 500)"),
            "interrupted 2 true true");
}

}  // namespace
}  // namespace hoplab::lua
