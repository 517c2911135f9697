// hop.terrain and hop.deadbeat from Lua: terrain objects in models, planned trajectories,
// infeasible targets, bad input.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

class PlannerBindingTest : public LuaTest {
 protected:
  void SetUp() override {
    ASSERT_EQ(eval(R"(
      fig4 = hop.terrain.steps{{x = 0, h = 0}, {x = 1.25, h = -0.08}, {x = 2.65, h = 0.08},
        {x = 3.65, h = 0.02}, {x = 4.85, h = 0.05}, {x = 6.35, h = -0.08}}
      return 1)"),
              "1");
  }
};

TEST_F(PlannerBindingTest, TerrainObjects) {
  EXPECT_EQ(eval("return fig4:height(3) .. ' ' .. fig4:height(-1) .. ' ' .. fig4:height(7)"),
            "0.08 0.0 -0.08");
  EXPECT_EQ(eval("return hop.terrain.flat(0.1):height(5)"), "0.1");
  Results random = results(
      "local a = hop.terrain.random_steps{seed = 3, length = 5, width = 0.5, max_height = 0.05} "
      "local b = hop.terrain.random_steps{seed = 3, length = 5, width = 0.5, max_height = 0.05} "
      "return {a = a:height(2.2), b = b:height(2.2)}");
  EXPECT_EQ(random.num("a"), random.num("b"));
  EXPECT_LE(std::abs(random.num("a")), 0.05);
  EXPECT_EQ(eval("return #fig4:profile{x_min = 0, x_max = 8}"), "12");
  // A terrain object and a Lua function of the same profile give the same step.
  Results r = results(R"(
    local s = hop.slip{}
    local a = s:step{y = 0.55, vx = 2.5, x = 1.0, alpha = 0.4, terrain = fig4}
    local b = s:step{y = 0.55, vx = 2.5, x = 1.0, alpha = 0.4,
                     terrain = function(x) return fig4:height(x) end}
    return {ok = a.ok, dy = a.y - b.y, foot_y = a.touchdown.foot_y})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_LT(std::abs(r.num("dy")), 1e-9);
  EXPECT_NEAR(r.num("foot_y"), -0.08, 1e-12);
}

TEST_F(PlannerBindingTest, PlannedSlipicHoldsTheApexAndTakesTheEnergyStep) {
  Results r = results(R"(
    -- 0.25 m segments reach far enough to store the 11.5 J step.
    local model = hop.slipic{leg = hop.leg{thigh = {length = 0.25}, shank = {length = 0.25}}}
    local planner = hop.deadbeat{model = model}
    local run = model:trajectory{y = 0.5, vx = 2.5, steps = 6, terrain = fig4,
      planner = planner, commands = {{hop = 1, y = 0.5, vx = 2.5}, {hop = 4, dE = 11.5}}}
    local m, g = 5.4, 9.81
    local E = m * g * 0.5 + 0.5 * m * 2.5^2 + 11.5
    local vx_after = math.sqrt(2 * (E - m * g * 0.5) / m)
    local worst_y, worst_vx, infeasible, dE_hops = 0, 0, 0, ""
    for i, h in ipairs(run.hops) do
      worst_y = math.max(worst_y, math.abs(h.y - 0.5))
      if not h.plan.feasible then infeasible = infeasible + 1 end
      if i >= 4 then worst_vx = math.max(worst_vx, math.abs(h.vx - vx_after)) end
      if h.dE ~= 0 then dE_hops = dE_hops .. i end
    end
    return {ok = run.ok, hops = #run.hops, worst_y = worst_y, worst_vx = worst_vx,
            infeasible = infeasible, dE_hops = dE_hops, plan_k = run.hops[1].plan.k})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_EQ(r.num("hops"), 6);
  EXPECT_LT(r.num("worst_y"), 1e-6);
  EXPECT_LT(r.num("worst_vx"), 1e-6);
  EXPECT_EQ(r.num("infeasible"), 0);
  EXPECT_EQ(r.str("dE_hops"), "4");
  EXPECT_EQ(r.num("plan_k"), 4000);  // the model's k, also with control = "alpha"
}

TEST_F(PlannerBindingTest, InfeasibleTargets) {
  EXPECT_NE(
      error_of("hop.deadbeat{model = hop.slip{}}:plan{apex = {y = 0.5, vx = 2.5}, "
               "target = {y = 0.15}}")
          .find("deadbeat:plan: no plan for the hop (height): target.y = 0.15 m is outside the "
                "apex heights reachable"),
      std::string::npos);
  Results closest = results(
      "local p = hop.deadbeat{model = hop.slip{}, on_infeasible = 'closest'}:plan{"
      "apex = {y = 0.5, vx = 2.5}, target = {y = 0.15}} return {feasible = p.feasible, "
      "miss = p.miss}");
  EXPECT_FALSE(closest.flag("feasible"));
  EXPECT_GT(closest.num("miss"), 0);
  // More energy than the leg's reach can store as pre-compression.
  EXPECT_NE(error_of("hop.deadbeat{model = hop.slipic{}}:plan{apex = {y = 0.5, vx = 2.5}, "
                     "target = {y = 0.5, dE = 11.5}}")
                .find("dE must be <= "),
            std::string::npos);
  // Plain SLIP cannot realise an energy change.
  EXPECT_NE(error_of("hop.deadbeat{model = hop.slip{}}:plan{apex = {y = 0.5, vx = 2.5}, "
                     "target = {y = 0.5, dE = 3}}")
                .find("dE must be 0"),
            std::string::npos);
  // A step higher than the apex can reach.
  EXPECT_NE(error_of("hop.deadbeat{model = hop.slipic{}}:plan{apex = {y = 0.5, vx = 2.5}, "
                     "target = {y = 0.5}, terrain = hop.terrain.steps{{x = -1, h = 0}, {x = -0.5, "
                     "h = 0.45}}}")
                .find("completes the hop"),
            std::string::npos);
}

TEST_F(PlannerBindingTest, ATrajectoryStoppedByAnInfeasiblePlanKeepsItsHopsAndRows) {
  // Hop 3 asks for an apex above the energy level: the planner has no plan for it.
  Results r = results(R"(
    local model = hop.slipic{}
    local two = model:trajectory{y = 0.5, vx = 2.5, steps = 2, terrain = fig4,
                                 planner = hop.deadbeat{model = model}}
    local r = model:trajectory{y = 0.5, vx = 2.5, steps = 5, terrain = fig4,
                               planner = hop.deadbeat{model = model},
                               commands = {{hop = 1, y = 0.5, vx = 2.5}, {hop = 3, y = 0.9}}}
    return {ok = r.ok, failure = r.failure, hop = r.hop, hops = #r.hops,
            y2 = r.hops[2].y, two_y2 = two.hops[2].y, rows = #r.trace, two_rows = #two.trace,
            reason = r.reason})");
  EXPECT_FALSE(r.flag("ok"));
  EXPECT_EQ(r.str("failure"), "infeasible");
  EXPECT_EQ(r.num("hop"), 3);
  EXPECT_EQ(r.num("hops"), 3);
  // Hops 1-2 and their rows are those of a run that stops after hop 2.
  EXPECT_EQ(r.num("y2"), r.num("two_y2"));
  EXPECT_EQ(r.num("rows"), r.num("two_rows"));
  EXPECT_EQ(r.str("reason").rfind("hop 3: planner:", 0), 0u) << r.str("reason");
}

TEST_F(PlannerBindingTest, AnEnergyChangeSomeAlphasCannotTakeIsPlanned) {
  // Issue 13: this failed with "dE must be <= 0 J" because one scanned alpha could not take it.
  Results p = results(
      "local p = hop.deadbeat{model = hop.slipic{}}:plan{apex = {y = 0.5, vx = 2.5}, "
      "target = {y = 0.5, dE = 0.1}} return {feasible = p.feasible, y = p.predicted.y, dE = p.dE}");
  EXPECT_TRUE(p.flag("feasible"));
  EXPECT_NEAR(p.num("y"), 0.5, 1e-9);
  EXPECT_EQ(p.num("dE"), 0.1);
}

TEST_F(PlannerBindingTest, FootholdAwarePlansAndEdgeContacts) {
  // The plain plan's foothold lies 1 cm before a riser: the aware planner trades speed for one
  // at least the margin away, and the model's own step lands there.
  Results r = results(R"(
    local m = hop.slipic{}
    local x = hop.deadbeat{model = m}:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}}
                .foothold_x
    local t = hop.terrain.steps{{x = 0, h = 0}, {x = x + 0.01, h = -0.05}}
    local p = hop.deadbeat{model = m, foothold_margin = 0.03, vx_tolerance = 0.3}:plan{
      apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}, terrain = t}
    local s = m:step{y = 0.5, vx = 2.5, alpha = p.alpha, dE = p.dE, terrain = t}
    return {adjusted = p.adjusted, edge_distance = p.edge_distance, ok = s.ok,
            foot_from_riser = math.abs(s.touchdown.foot_x - (x + 0.01)), y = s.y, vx = s.vx})");
  EXPECT_TRUE(r.flag("adjusted"));
  EXPECT_GE(r.num("edge_distance"), 0.03);
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_GE(r.num("foot_from_riser"), 0.03 - 1e-9);
  EXPECT_NEAR(r.num("y"), 0.5, 1e-6);
  EXPECT_NEAR(r.num("vx"), 2.5, 0.3 + 1e-6);
  // The same foothold 1 cm from the edge is an edge contact for a 2 cm foot, and fine when
  // edges are allowed.
  Results e = results(R"(
    local x = hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = 0.32}.touchdown.foot_x
    local t = hop.terrain.steps{{x = 0, h = 0}, {x = x + 0.01, h = -0.05}}
    local a = hop.slipic{foot_radius = 0.02}:step{y = 0.5, vx = 2.5, alpha = 0.32, terrain = t}
    local b = hop.slipic{foot_radius = 0.02, edge_contact = "allow"}:step{y = 0.5, vx = 2.5,
                                                                          alpha = 0.32, terrain = t}
    return {failure = a.failure, allowed = b.ok})");
  EXPECT_EQ(e.str("failure"), "edge_contact");
  EXPECT_TRUE(e.flag("allowed"));
}

TEST_F(PlannerBindingTest, BadInput) {
  EXPECT_EQ(error_of("hop.deadbeat{}"),
            "test:1: hop.deadbeat: model must be a hopping model, got nil");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, control = 'x'}"),
            "test:1: hop.deadbeat: control must be one of \"alpha\", \"k\", got \"x\"");
  EXPECT_EQ(error_of("hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4, planner = "
                     "hop.deadbeat{model = hop.slip{}}}"),
            "test:1: slip:trajectory: alpha must be left to the planner (it is given planner=), "
            "got a value");
  EXPECT_EQ(error_of("local m = hop.slip{} m:trajectory{y = 0.5, vx = 2.5, planner = "
                     "hop.deadbeat{model = m}, commands = {{hop = 2, y = 0.5}}}"),
            "test:1: slip:trajectory: commands[1].hop must be 1 (the first command sets hop 1's "
            "target), got 2");
  EXPECT_EQ(error_of("hop.terrain.steps{{x = 0, h = 0}, {x = 1}}"),
            "test:1: hop.terrain.steps: steps[2].h must be given (a number, m), got nil");
  EXPECT_EQ(
      error_of("hop.terrain.random_steps{seed = -1, length = 1, width = 0.1, "
               "max_height = 0.1}"),
      "test:1: hop.terrain.random_steps: seed must be a whole number in [0, 9007199254740992], "
      "got -1");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, foothold_margin = -0.01}"),
            "test:1: hop.deadbeat: foothold_margin must be in [0, 1], got -0.01");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, swing_clearance = -0.01}"),
            "test:1: hop.deadbeat: swing_clearance must be in [0, 1], got -0.01");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, swing_clearance = 1/0}"),
            "test:1: hop.deadbeat: swing_clearance must be finite and in [0, 1], got inf");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, vx_tolerance = 0/0}"),
            "test:1: hop.deadbeat: vx_tolerance must be finite and in [0, 10], got nan");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, continuity = 1}"),
            "test:1: hop.deadbeat: continuity must be true or false, got 1");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, lookahead = 3}"),
            "test:1: hop.deadbeat: lookahead must be a whole number in [0, 2], got 3");
  EXPECT_EQ(error_of("hop.deadbeat{model = hop.slip{}, y_tolerance = 0.7}:plan{apex = {y = 0.5, "
                     "vx = 2.5}, target = {y = 0.5}}"),
            "test:1: deadbeat:plan: y_tolerance must be < the target apex's height above the "
            "ground, 0.5 m, got 0.7");
  EXPECT_EQ(error_of("hop.slip{edge_contact = 'maybe'}"),
            "test:1: hop.slip: edge_contact must be one of \"fail\", \"allow\", got \"maybe\"");
  EXPECT_EQ(error_of("hop.slipic{foot_radius = 0}"),
            "test:1: hop.slipic: foot_radius must be in (0, 0.05], got 0");
  // Overlapping and unsorted steps.
  EXPECT_EQ(error_of("hop.terrain.steps{{x = 0, h = 0}, {x = 1, h = 0.1}, {x = 1, h = 0.2}}"),
            "test:1: hop.terrain.steps: steps[3].x must be > the previous x = 1, got 1");
  EXPECT_EQ(error_of("hop.terrain.steps{{x = 0, h = 0}, {x = 1, h = 0.1}, {x = 0.5, h = 0.2}}"),
            "test:1: hop.terrain.steps: steps[3].x must be > the previous x = 1, got 0.5");
  EXPECT_NE(error_of("hop.terrain.from_csv('/nonexistent.csv')")
                .find("hop.terrain.from_csv: path must be a readable CSV file"),
            std::string::npos);
}

TEST_F(PlannerBindingTest, HorizonAndTheExplainedInfeasibleHop) {
  // Bad input names the function, the option, the rule and the value.
  const std::pair<const char*, const char*> bad[] = {
      {"horizon = 5", "hop.deadbeat: horizon must be a whole number in [1, 4], got 5"},
      {"horizon = 0", "hop.deadbeat: horizon must be a whole number in [1, 4], got 0"},
      {"horizon = 2, lookahead = 1",
       "hop.deadbeat: lookahead must be 0 with horizon > 1 (the horizon plans the hops ahead "
       "itself), got 1"},
      {"terrain_noise = -0.01", "hop.deadbeat: terrain_noise must be in [0, 1], got -0.01"},
      {"terrain_noise = 0/0", "hop.deadbeat: terrain_noise must be finite and in [0, 1], got nan"},
      {"terrain_noise = math.huge",
       "hop.deadbeat: terrain_noise must be finite and in [0, 1], got inf"},
      {"sensing_horizon = 0", "hop.deadbeat: sensing_horizon must be > 0, got 0"},
      {"noise_margin = -1", "hop.deadbeat: noise_margin must be in [0, 10], got -1"},
      {"noise_margin = 0/0", "hop.deadbeat: noise_margin must be finite and in [0, 10], got nan"},
      {"noise_margin = math.huge",
       "hop.deadbeat: noise_margin must be finite and in [0, 10], got inf"},
  };
  for (const auto& [options, message] : bad) {
    const std::string error =
        error_of(std::string("hop.deadbeat{model = hop.slipic{}, ") + options + "}");
    EXPECT_NE(error.find(message), std::string::npos) << error;
  }
  // A run whose first foothold is forced onto the edge at x = 0.5 m: the hop's record says
  // which constraint has no solution, in numbers.
  Results r = results(R"(
    local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
    local terrain = hop.terrain.random_steps{seed = 2, length = 10, width = 0.5, max_height = 0.06}
    local planner = hop.deadbeat{model = hop.slipic{leg = leg}, foothold_margin = 0.03,
                                 y_tolerance = 0.003, vx_tolerance = 0.2, horizon = 2}
    local run = hop.slipic{leg = leg}:trajectory{y = 0.5, vx = 2.2, steps = 3, dt = 1e-2,
                                                terrain = terrain, planner = planner}
    local why = run.hops[#run.hops].infeasible
    return {ok = run.ok, failure = run.failure, reason = run.reason, constraint = why.constraint,
            lo = why.foothold_min, hi = why.foothold_max, blocked_lo = why.blocked[1].lo,
            blocked_hi = why.blocked[1].hi})");
  EXPECT_FALSE(r.flag("ok"));
  EXPECT_EQ(r.str("failure"), "infeasible");
  EXPECT_EQ(r.str("constraint"), "foothold");
  EXPECT_EQ(r.str("reason").rfind("hop 1: planner: no plan for the hop (foothold)", 0), 0u)
      << r.str("reason");
  EXPECT_LT(r.num("lo"), 0.5);
  EXPECT_GT(r.num("hi"), 0.5);
  EXPECT_LE(r.num("blocked_lo"), 0.5 - 0.03 + 1e-3);
  EXPECT_GE(r.num("blocked_hi"), 0.5 + 0.03 - 1e-3);
}

TEST_F(PlannerBindingTest, TheSwingRuleKeepsTheLiftedFootOffTheNextStep) {
  // Random steps up to 8 cm where the planned ODE leg (mu = 1) scuffs the next higher step just
  // after lift-off (found by the terrain benchmark): with swing_clearance = 1 cm no hop scuffs.
  // Independently of the rule's code, the run's trace (a row every millisecond, the foot moving
  // about 2 mm between rows) is read: every flight row after lift-off lies above the ground.
  Results r = results(R"(
    local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
    local out = {}
    for _, seed in ipairs{16, 18} do
      local terrain = hop.terrain.random_steps{seed = seed, length = 10, width = 0.5,
                                               max_height = 0.08}
      for _, clearance in ipairs{0, 0.01} do
        local planner = hop.deadbeat{model = hop.slipic{leg = leg}, horizon = 3,
                                     foothold_margin = 0.03, y_tolerance = 0.003,
                                     vx_tolerance = 0.2, swing_clearance = clearance}
        local run = hop.legsim{leg = leg, terrain = terrain, mu = 1}:run{
            y = 0.5, vx = 2.2, steps = 8, planner = planner}
        local scuffs = 0
        for _, h in ipairs(run.hops) do scuffs = scuffs + h.scuffs end
        local key = "s" .. seed .. (clearance > 0 and "_rule" or "_none")
        out[key .. "_scuffs"] = scuffs
        if clearance > 0 then
          out[key .. "_hops"] = #run.hops
          local tr = run.trace
          local t, fx, fy = tr:column("t"), tr:column("foot_x"), tr:column("foot_y")
          local below = 0
          for k = 1, #run.hops - 1 do
            local lo, td = run.hops[k].liftoff, run.hops[k + 1].touchdown
            for i = 1, #t do
              if t[i] > lo.t + 2e-3 and t[i] < td.t - 2e-3 then
                if fy[i] < terrain:height(fx[i]) then below = below + 1 end
              end
            end
          end
          out[key .. "_below"] = below
        end
      end
    end
    return out)");
  for (const char* seed : {"s16", "s18"}) {
    const std::string s = seed;
    EXPECT_GE(r.num(s + "_none_scuffs"), 1) << s;  // the case the rule is for
    EXPECT_EQ(r.num(s + "_rule_scuffs"), 0) << s;
    EXPECT_EQ(r.num(s + "_rule_hops"), 8) << s;
    EXPECT_EQ(r.num(s + "_rule_below"), 0) << s;
  }
}

// Regression (terrain benchmark, gap 0.3 m, seed 5): the run's targets after hop 1 hold the hop's
// own start energy (dE = 0), so speed traded on one hop is the next one's target; the oracle held
// the start apex's energy instead, kept every apex within vx_tolerance of 2.2 m/s and called this
// instance infeasible (2 hops) while the horizon-3 run crosses it, its speed climbing to 2.6 m/s.
// The run is the witness: the oracle must find a crossing.
TEST_F(PlannerBindingTest, TheOracleCrossesWhereTheRunCrosses) {
  Results r = results(R"(
    local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
    local function planner(h)
      return hop.deadbeat{model = hop.slipic{leg = leg}, horizon = h, foothold_margin = 0.03,
                          y_tolerance = 0.003, vx_tolerance = 0.2, swing_clearance = 0.01}
    end
    local gaps = {}
    for i = 0, 3 do gaps[#gaps + 1] = {1.35 + 1.3 * i, 1.65 + 1.3 * i} end
    local t = hop.terrain.gaps{gaps = gaps, terrain = 0}
    local run = hop.slipic{leg = leg}:trajectory{y = 0.5, vx = 2.2, steps = 8, dt = 1e-2,
                                                 terrain = t, planner = planner(3)}
    local o = planner(1):crossing{apex = {y = 0.5, vx = 2.2}, hops = 8, terrain = t}
    return {run = run.ok and #run.hops == 8, vx = run.hops[8].vx, crossable = o.crossable,
            decided = o.decided, hops = o.hops})");
  ASSERT_TRUE(r.flag("run"));
  EXPECT_GT(r.num("vx"), 2.2 + 0.2);  // the run's speed left the start apex's tolerance
  EXPECT_TRUE(r.flag("decided"));
  EXPECT_TRUE(r.flag("crossable"));
  EXPECT_EQ(r.num("hops"), 8);
}
}  // namespace
}  // namespace hoplab::lua
