// hop.slipic from Lua: the touchdown reset against the leg's impact map, energy, bad input.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using SlipicBindingTest = LuaTest;

TEST_F(SlipicBindingTest, ResetIsTheImpactMapAndTheLossIsStoredInTheSpring) {
  EXPECT_EQ(eval(R"(
    local leg, k, alpha = hop.leg{knee = "backward"}, 3500, hop.deg(15)
    local s = hop.slipic{leg = leg, k = k}
    local r = s:step{y = 0.5, vx = 2.5, alpha = alpha}
    local td = r.touchdown  -- the pre-impact CoG state
    local loss = leg:impact_loss{alpha = alpha, l = 0.3, vx = td.vx, vy = td.vy}
    local m = leg:params().total_mass
    local E0 = m * 9.81 * 0.5 + 0.5 * m * 2.5^2
    local E1 = m * 9.81 * r.y + 0.5 * m * r.vx^2
    return math.abs(r.loss - loss.dE) < 1e-12 and math.abs(0.5 * k * r.dl^2 - r.loss) < 1e-12
       and math.abs(r.l0_stance - 0.3 - r.dl) < 1e-15 and math.abs(E1 - E0) / E0 < 1e-9)"),
            "true");
}

TEST_F(SlipicBindingTest, EnergyChangeRaisesTheApexEnergyByDE) {
  EXPECT_EQ(eval(R"(
    local s = hop.slipic{}
    local m = s:params().leg.body_mass + s:params().leg.thigh.mass + s:params().leg.shank.mass
    local r = s:step{y = 0.5, vx = 2.5, alpha = hop.deg(18), dE = 2}
    local E0 = m * 9.81 * 0.5 + 0.5 * m * 2.5^2
    local E1 = m * 9.81 * r.y + 0.5 * m * r.vx^2
    return math.abs(E1 - E0 - 2) < 1e-8)"),
            "true");
}

TEST_F(SlipicBindingTest, BadInput) {
  EXPECT_EQ(error_of("hop.slipic{leg = 5}"), "test:1: hop.slipic: leg must be a hop.Leg, got 5");
  EXPECT_EQ(error_of("hop.slipic{k = 0}"), "test:1: hop.slipic: k must be > 0, got 0");
  EXPECT_NE(error_of("hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = 0.3, dE = -100}")
                .find("slipic:step: dE must be >= -loss"),
            std::string::npos);
  EXPECT_NE(error_of("hop.slipic{l0 = 0.5}").find("hop.slipic: l0 must be"), std::string::npos);
}

}  // namespace
}  // namespace hoplab::lua
