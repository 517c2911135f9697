// hop.leg from Lua: parameters in and out, and errors naming the parameter.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using LegBindingTest = LuaTest;

TEST_F(LegBindingTest, ParametersRoundTrip) {
  Results p = results(
      "local p = hop.leg{body_mass = 4, thigh = {mass = 1}, knee = 'backward'}"
      ":params() return {body = p.body_mass, thigh = p.thigh.mass, knee = p.knee, "
      "shank = p.shank.length, total = p.total_mass}");
  EXPECT_EQ(p.num("body"), 4);
  EXPECT_EQ(p.num("thigh"), 1);
  EXPECT_EQ(p.str("knee"), "backward");
  EXPECT_EQ(p.num("shank"), 0.2);          // the default segment kept
  EXPECT_EQ(p.num("total"), 4 + 1 + 0.6);  // with the default shank mass
}

TEST_F(LegBindingTest, PostureFootIsAtAlphaAndLFromTheCog) {
  // The foot is at the end of the shank: hip + thigh + shank, written out here.
  Results r = results(R"(
    local leg = hop.leg{}
    local p = leg:posture{alpha = hop.deg(17.8), l = 0.3, x = 1, y = 0.5}
    local q = p.q
    local foot_x = q[1] + 0.2 * math.sin(q[3]) + 0.2 * math.sin(q[3] + q[4])
    local foot_y = q[2] - 0.2 * math.cos(q[3]) - 0.2 * math.cos(q[3] + q[4])
    local cog = leg:cog(q)
    local dx, dy = foot_x - cog.x, foot_y - cog.y
    return {cog_x = cog.x, cog_y = cog.y, l = math.sqrt(dx * dx + dy * dy),
            alpha = math.atan(dx, -dy), inner = p.inner_knee, knee = q[4]})");
  EXPECT_NEAR(r.num("cog_x"), 1, 1e-12);
  EXPECT_NEAR(r.num("cog_y"), 0.5, 1e-12);
  EXPECT_NEAR(r.num("l"), 0.3, 1e-12);
  EXPECT_NEAR(r.num("alpha"), 17.8 * M_PI / 180, 1e-12);
  EXPECT_NEAR(r.num("inner"), M_PI - std::abs(r.num("knee")), 1e-15);
}

TEST_F(LegBindingTest, ImpactLossMatchesTheImpactMap) {
  // v+ = C v-, and dE = m/2 (|v-|^2 - |v+|^2) with m the leg's total mass.
  Results r = results(R"(
    local leg = hop.leg{}
    local C = leg:impact_map{alpha = 0.3, l = 0.3}
    local loss = leg:impact_loss{alpha = 0.3, l = 0.3, vx = 2.5, vy = -2}
    local vx = C[1][1] * 2.5 + C[1][2] * -2
    local vy = C[2][1] * 2.5 + C[2][2] * -2
    local m = leg:params().total_mass
    return {vx = loss.vx, vy = loss.vy, dE = loss.dE, vx_map = vx, vy_map = vy,
            dE_map = 0.5 * m * (2.5^2 + 2^2 - vx^2 - vy^2)})");
  EXPECT_NEAR(r.num("vx"), r.num("vx_map"), 1e-12);
  EXPECT_NEAR(r.num("vy"), r.num("vy_map"), 1e-12);
  EXPECT_NEAR(r.num("dE"), r.num("dE_map"), 1e-10);
  EXPECT_GT(r.num("dE"), 0);
}

TEST_F(LegBindingTest, BadInput) {
  EXPECT_EQ(error_of("hop.leg{thigh = {mass = -1}}"),
            "test:1: hop.leg: thigh.mass must be > 0, got -1");
  EXPECT_EQ(error_of("hop.leg{thigh = 3}"),
            "test:1: hop.leg: thigh must be a table of options, got 3");
  EXPECT_EQ(
      error_of("hop.leg{shank = {lenght = 1}}"),
      "test:1: hop.leg: unknown option shank.lenght; did you mean 'length'? (known: mass, length, "
      "com, inertia)");
  EXPECT_EQ(error_of("hop.leg{knee = 'sideways'}"),
            "test:1: hop.leg: knee must be one of \"forward\", \"backward\", got \"sideways\"");
  EXPECT_EQ(error_of("hop.leg{}:cog({1, 2, 3})"),
            "test:1: leg:cog: q must be a list of 4 numbers, got a list of 3");
  EXPECT_EQ(error_of("hop.leg{}:posture{alpha = 0}"),
            "test:1: leg:posture: l must be given (a number, m), got nil");
  EXPECT_EQ(error_of("hop.leg{}:osc_torque{q = {0, 0, 0.5, -1}, qd = {0, 0, 0, 0}}"),
            "test:1: leg:osc_torque: F must be given (a list of numbers, N), got nil");
  EXPECT_EQ(error_of("local leg = hop.leg{} leg.cog(5, {0, 0, 0, 0})"),
            "test:1: leg:cog: self must be a hop.Leg, got 5");
}

}  // namespace
}  // namespace hoplab::lua
