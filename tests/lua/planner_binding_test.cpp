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
  EXPECT_NE(error_of("hop.deadbeat{model = hop.slip{}}:plan{apex = {y = 0.5, vx = 2.5}, "
                     "target = {y = 0.15}}")
                .find("deadbeat:plan: target.y must be reachable"),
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
  EXPECT_NE(error_of("hop.terrain.from_csv('/nonexistent.csv')")
                .find("hop.terrain.from_csv: path must be a readable CSV file"),
            std::string::npos);
}

}  // namespace
}  // namespace hoplab::lua
