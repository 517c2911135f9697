// hop.legsim from Lua: a short run against its SLIPic reference, planned runs, bad input.
#include "hoplab/core/interrupt.hpp"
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
  Results fall = results(
      "local r = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, terrain = -1000} "
      "return {ok = r.ok, failure = r.failure}");
  EXPECT_FALSE(fall.flag("ok"));
  EXPECT_EQ(fall.str("failure"), "no_touchdown");
  EXPECT_EQ(error_of("hop.legsim{dt = 0}"),
            "test:1: hop.legsim: dt must be in [1e-6, 0.01], got 0");
  EXPECT_EQ(error_of("hop.legsim{g = 1e300}"),
            "test:1: hop.legsim: g must be in (0, 1000], got 1e300");
  EXPECT_EQ(error_of("hop.legsim{leg = hop.leg{thigh = {inertia = 1e308}}}"),
            "test:1: hop.legsim: thigh.inertia must be in [0, 1e4] kg m^2 (the ODE leg), got "
            "1e308");
  EXPECT_NE(error_of("hop.legsim{flight_bandwidth = 1e308}").find("flight_bandwidth must be in"),
            std::string::npos);
  EXPECT_NE(error_of("hop.legsim{dt = 0.05}").find("hop.legsim: dt must be"), std::string::npos);
  EXPECT_NE(error_of("hop.legsim{l0 = 0.5}").find("hop.legsim: l0 must be"), std::string::npos);
  EXPECT_EQ(error_of("hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, steps = 0}"),
            "test:1: legsim:run: steps must be a whole number in [1, 1e6], got 0");
  EXPECT_EQ(error_of("hop.knee_torque{hop = 1}"),
            "test:1: hop.knee_torque: trace must be given (a sim:run trace), got nil");
}

TEST_F(LegSimBindingTest, HopsReportEdgesEarlyLiftOffAndTorque) {
  Results h = results(R"(
    local h = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.32}.hops[1]
    return {edge = h.edge_contact, early = h.early_liftoff, peak = h.peak_torque})");
  EXPECT_FALSE(h.flag("edge"));
  EXPECT_FALSE(h.flag("early"));
  EXPECT_GT(h.num("peak"), 10);
  EXPECT_LT(h.num("peak"), 100);
  EXPECT_EQ(eval("local r = hop.legsim{hip_torque_limit = 20, knee_torque_limit = 20, "
                 "on_saturation = 'fail'}:run{y = 0.5, vx = 2.5, alpha = 0.32} return r.failure"),
            "torque_saturated");
  // Flagged (the default): the hop goes on with the torque the motors give, and counts.
  Results flagged = results(R"(
    local h = hop.legsim{knee_torque_limit = 20}:run{y = 0.5, vx = 2.5, alpha = 0.32}.hops[1]
    return {saturated = h.saturated_steps, demand = h.peak_demand})");
  EXPECT_GT(flagged.num("saturated"), 0);
  EXPECT_GT(flagged.num("demand"), 20);
}

TEST_F(LegSimBindingTest, PhysicalLimitsAreCheckedNamingTheRule) {
  EXPECT_EQ(error_of("hop.legsim{mu = -1}"), "test:1: hop.legsim: mu must be >= 0, got -1");
  EXPECT_EQ(error_of("hop.legsim{clearance = 0 / 0}"),
            "test:1: hop.legsim: clearance must be finite and in [0, 1], got nan");
  EXPECT_EQ(error_of("hop.legsim{knee_torque_limit = 0}"),
            "test:1: hop.legsim: knee_torque_limit must be > 0 (math.huge: no limit), got 0");
  EXPECT_EQ(error_of("hop.legsim{hip_speed_limit = -math.huge}"),
            "test:1: hop.legsim: hip_speed_limit must be finite and > 0 (math.huge: no limit), "
            "got -inf");
  EXPECT_EQ(error_of("hop.legsim{reach_margin = 0.2}"),
            "test:1: hop.legsim: reach_margin must be < 0.0555556 m (the leg's reach "
            "0.355556 m less l0), got 0.2");
  // A knee that cannot hold the robot's weight standing at l0.
  EXPECT_NE(error_of("hop.legsim{knee_torque_limit = 0.5}").find("knee_torque_limit must be >= "),
            std::string::npos);
  EXPECT_NE(error_of("hop.legsim{on_saturation = 'clip'}").find("on_saturation must be one of"),
            std::string::npos);
  EXPECT_NE(error_of("hop.legsim{}:model{map = 'periodic'}").find("map must be one of"),
            std::string::npos);
  // A row more often than a step (the issue's trace_dt = 1e-9 ran for minutes, 170 MB/s).
  EXPECT_EQ(
      error_of("hop.legsim{trace_dt = 1e-9}"),
      "test:1: hop.legsim: trace_dt must be 0 (a row every step) or >= dt = 1e-4 s, got 1e-9");
  // Inputs whose hop could never be simulated name themselves, not the trace (issue 27).
  EXPECT_EQ(error_of("hop.legsim{}:run{y = 1e308, vx = 2.5, alpha = 0.3}"),
            "test:1: legsim:run: y must be within 1e6 m of the ground (the ODE leg's "
            "coordinates), got 1e308");
  EXPECT_EQ(error_of("hop.legsim{k = 1e-308}"),
            "test:1: hop.legsim: k must be >= m g / l0 = 176.58 N/m (a spring that holds the "
            "robot's weight within l0), got 1e-308");
  // Unlimited motors when asked.
  EXPECT_EQ(eval("return hop.legsim{hip_torque_limit = math.huge}:params().actuators.hip.torque"),
            "nil");
}

TEST_F(LegSimBindingTest, ALegThatLandsMidSwingIsAHopNotACommandError) {
  // Seed 92 of the rough-ground study: hop 5's foot meets a step up while the leg still swings
  // (0.9 rad short of its alpha); the impact leaves the CoG faster than before (a negative
  // eq. 17 loss), which the pre-compression refused as a bad dE, ending the run.
  Results r = results(R"(
    local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
    local sim = hop.legsim{leg = leg, terrain = hop.terrain.random_steps{seed = 92, length = 10,
                                                                          width = 0.6,
                                                                          max_height = 0.05}}
    local planner = hop.deadbeat{model = hop.slipic{leg = leg}, foothold_margin = 0.03,
                                 y_tolerance = 0.003, vx_tolerance = 0.2, lookahead = 2}
    local run = sim:run{y = 0.5, vx = 2.0, steps = 8, planner = planner}
    local h = run.hops[5]
    return {failure = run.failure or "none", hops = #run.hops, loss = h.loss, dl = h.dl,
            alpha_error = h.alpha_error})");
  EXPECT_NE(r.str("failure"), "command_error");
  EXPECT_LT(r.num("loss"), 0);
  EXPECT_EQ(r.num("dl"), 0);
  EXPECT_LT(r.num("alpha_error"), -0.5);
}

TEST_F(LegSimBindingTest, ATerrainFunctionThatRunsItsOwnSimulationIsAnError) {
  // Issue 27: the inner run reset the ODE world under the outer one, which went on from the
  // inner run's end and returned a wrong hop as ok. Now the terrain function's call fails, and
  // with it the outer run, naming the rule; the simulation is free again afterwards.
  const char* setup = R"(
    sim, calls = nil, 0
    sim = hop.legsim{terrain = function(x)
      calls = calls + 1
      if calls == 50 then sim:run{y = 0.5, vx = 2.5, alpha = 0.3} end
      return 0
    end})";
  eval(setup);
  const std::string error = error_of("sim:run{y = 0.5, vx = 2.5, alpha = 0.3}");
  EXPECT_NE(error.find("legsim:run: terrain function failed at x = "), std::string::npos) << error;
  EXPECT_NE(error.find("legsim:run: self must be a simulation that is not running (a callback "
                       "of its own run called it)"),
            std::string::npos)
      << error;
  EXPECT_EQ(eval("return sim:run{y = 0.5, vx = 2.5, alpha = 0.3, terrain = 0}.ok"), "true");
}

TEST_F(LegSimBindingTest, TheModelSaysWhichReturnMapItIsAndHopsReportTheirPhysics) {
  Results r = results(R"(
    local sim = hop.legsim{}
    local running, reset = sim:model(), sim:model{map = "reset"}
    local a = running:step{y = 0.5, vx = 2.5, alpha = 0.32}
    local b = reset:step{y = 0.5, vx = 2.5, alpha = 0.32}
    local h = sim:run{y = 0.5, vx = 2.5, alpha = 0.32}.hops[1]
    return {a = a.y, b = b.y, map = running:params().return_map,
            reset_map = reset:params().return_map, alpha_error = h.alpha_error,
            residual = h.energy_residual, work = h.actuator_work, ground = h.contact_work,
            ratio = h.impact_friction_ratio, scuffs = h.scuffs})");
  EXPECT_EQ(r.str("map"), "continuous");
  EXPECT_EQ(r.str("reset_map"), "reset");
  EXPECT_NEAR(r.num("a"), r.num("b"), 2e-3);  // the long flight's swing arrives in time
  EXPECT_LT(std::abs(r.num("alpha_error")), 1e-3);
  EXPECT_LT(std::abs(r.num("residual")), 0.02 * std::abs(r.num("work")) + 0.02);
  EXPECT_LT(r.num("ground"), 0);  // the touchdown takes energy
  EXPECT_GT(r.num("ratio"), 0);
  EXPECT_EQ(r.num("scuffs"), 0);
}

TEST_F(LegSimBindingTest, ARunStoppedByAnInfeasiblePlanKeepsItsHops) {
  // Hop 3 asks for an apex above the energy level: the planner has no plan for it.
  Results r = results(R"(
    local model = hop.slipic{}
    local r = hop.legsim{}:run{y = 0.5, vx = 2.5, steps = 5, planner = hop.deadbeat{model = model},
                              commands = {{hop = 1, y = 0.5, vx = 2.5}, {hop = 3, y = 0.9}}}
    return {ok = r.ok, failure = r.failure, hop = r.hop, hops = #r.hops, ok1 = r.hops[1].ok,
            ok2 = r.hops[2].ok, y2 = r.hops[2].y, ok3 = r.hops[3].ok, reason = r.reason,
            rows = #r.trace})");
  EXPECT_FALSE(r.flag("ok"));
  EXPECT_EQ(r.str("failure"), "infeasible");
  EXPECT_EQ(r.num("hop"), 3);
  EXPECT_EQ(r.num("hops"), 3);
  EXPECT_TRUE(r.flag("ok1"));
  EXPECT_TRUE(r.flag("ok2"));
  EXPECT_NEAR(r.num("y2"), 0.5, 5e-3);
  EXPECT_FALSE(r.flag("ok3"));
  EXPECT_EQ(r.str("reason").rfind("hop 3: planner: target.y must be <=", 0), 0u) << r.str("reason");
  EXPECT_GT(r.num("rows"), 1000);
}

TEST_F(LegSimBindingTest, AnAlphaFunctionThatRaisesEndsTheRunAtItsHop) {
  Results r = results(R"(
    local a = hop.slipic{}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local r = hop.legsim{}:run{y = 0.5, vx = 2.5, steps = 3, alpha = function(hop)
      if hop == 2 then error("no alpha for hop 2") end
      return a
    end}
    return {failure = r.failure, hop = r.hop, ok1 = r.hops[1].ok, reason = r.reason})");
  EXPECT_EQ(r.str("failure"), "command_error");
  EXPECT_EQ(r.num("hop"), 2);
  EXPECT_TRUE(r.flag("ok1"));
  EXPECT_EQ(r.str("reason"), "hop 2: alpha function failed at hop 2: test:4: no alpha for hop 2");
  EXPECT_EQ(eval("return hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = function() return 'x' end}"
                 ".reason"),
            "hop 1: alpha must be a function returning a number (rad), got \"x\" at hop 1");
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
