// hop.slipic from Lua: the touchdown reset against the leg's impact map, energy, bad input.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using SlipicBindingTest = LuaTest;

TEST_F(SlipicBindingTest, ResetIsTheImpactMapAndTheLossIsStoredInTheSpring) {
  Results r = results(R"(
    local leg, alpha = hop.leg{knee = "backward"}, hop.deg(15)
    local s = hop.slipic{leg = leg, k = 3500}
    local r = s:step{y = 0.5, vx = 2.5, alpha = alpha}
    local td, lo = r.touchdown, r.liftoff  -- td: the pre-impact CoG state
    local loss = leg:impact_loss{alpha = alpha, l = 0.3, vx = td.vx, vy = td.vy}
    -- The trajectory's rows: at touchdown a pre-impact and a post-impact row share the time;
    -- the post-impact one's spring energy is what the pre-compression stored.
    local tr = s:trajectory{y = 0.5, vx = 2.5, alpha = alpha}.trace
    local t, spring = tr:column("t"), tr:column("E_spring")
    local stored
    for i = 2, #t do if t[i] == t[i - 1] then stored = spring[i] end end
    local m = leg:params().total_mass
    return {loss = r.loss, impact_loss = loss.dE, stored = stored,
            liftoff_length = math.sqrt((lo.x - lo.foot_x)^2 + (lo.y - lo.foot_y)^2),
            l0_stance = r.l0_stance,
            drift = (m * 9.81 * r.y + 0.5 * m * r.vx^2 - (m * 9.81 * 0.5 + 0.5 * m * 2.5^2))})");
  EXPECT_NEAR(r.num("loss"), r.num("impact_loss"), 1e-12);
  EXPECT_NEAR(r.num("stored"), r.num("loss"), 1e-9);
  // Lift-off comes when the leg is back at its stance rest length l0+ (eq. 16).
  EXPECT_NEAR(r.num("liftoff_length"), r.num("l0_stance"), 1e-9);
  EXPECT_GT(r.num("l0_stance"), 0.3);
  EXPECT_LT(std::abs(r.num("drift")), 1e-8);  // the loss is put back: the apex energy holds
}

TEST_F(SlipicBindingTest, EnergyChangeRaisesTheApexEnergyByDE) {
  Results r = results(R"(
    local s = hop.slipic{}
    local m = s:params().m
    local r = s:step{y = 0.5, vx = 2.5, alpha = hop.deg(18), dE = 2}
    return {gain = m * 9.81 * r.y + 0.5 * m * r.vx^2 - (m * 9.81 * 0.5 + 0.5 * m * 2.5^2),
            E = r.E, E0 = m * 9.81 * 0.5 + 0.5 * m * 2.5^2})");
  EXPECT_NEAR(r.num("gain"), 2, 1e-8);
  EXPECT_NEAR(r.num("E") - r.num("E0"), 2, 1e-8);
}

TEST_F(SlipicBindingTest, BadInput) {
  EXPECT_EQ(error_of("hop.slipic{leg = 5}"), "test:1: hop.slipic: leg must be a hop.Leg, got 5");
  EXPECT_EQ(error_of("hop.slipic{k = 0}"), "test:1: hop.slipic: k must be > 0, got 0");
  EXPECT_NE(error_of("hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = 0.3, dE = -100}")
                .find("slipic:step: dE must be >= -loss"),
            std::string::npos);
  EXPECT_NE(error_of("hop.slipic{l0 = 0.5}").find("hop.slipic: l0 must be"), std::string::npos);
  EXPECT_EQ(error_of("hop.slipic{reach_margin = -0.001}"),
            "test:1: hop.slipic: reach_margin must be >= 0, got -0.001");
  EXPECT_EQ(error_of("hop.slipic{reach_margin = 0.1}"),
            "test:1: hop.slipic: reach_margin must be < 0.0555556 m (the leg's reach "
            "0.355556 m less l0), got 0.1");
  // A commanded energy whose l0+ comes within the margin of the stretched leg is refused, and
  // a smaller margin lets it through.
  const char* step = ":step{y = 0.5, vx = 2.5, alpha = 0.32, dE = 3}";
  EXPECT_NE(error_of(std::string("hop.slipic{}") + step).find("within the leg's reach less"),
            std::string::npos);
  EXPECT_EQ(eval(std::string("return hop.slipic{reach_margin = 0}") + step + ".ok"), "true");
}

}  // namespace
}  // namespace hoplab::lua
