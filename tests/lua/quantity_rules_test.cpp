// One rule per physical quantity: every function that takes a gravity or an angle of attack
// refuses and accepts the same values, with the same rule in its message.
#include <cmath>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using QuantityRulesTest = LuaTest;

TEST_F(QuantityRulesTest, EveryGravityHasTheSameRule) {
  const char* const calls[] = {
      "hop.slip{g = %s}",
      "hop.slipic{g = %s}",
      "hop.legsim{g = %s}",
      "hop.leg{}:osc_torque{q = {0, 0.3, 0.6, -1.1}, qd = {0, 0, 0, 0}, F = {0, 50}, g = %s}",
  };
  for (const char* call : calls) {
    char chunk[256];
    std::snprintf(chunk, sizeof chunk, call, "2000");
    EXPECT_NE(error_of(chunk).find("g must be in (0, 1000], got 2000"), std::string::npos)
        << chunk << ": " << error_of(chunk);
    std::snprintf(chunk, sizeof chunk, call, "0");
    EXPECT_NE(error_of(chunk).find("g must be in (0, 1000], got 0"), std::string::npos) << chunk;
    std::snprintf(chunk, sizeof chunk, call, "1000");  // the bound itself is a gravity
    EXPECT_EQ(error_of(chunk).find("g must"), std::string::npos)
        << chunk << ": " << error_of(chunk);
  }
}

TEST_F(QuantityRulesTest, EveryAngleOfAttackHasTheSameRule) {
  const char* const calls[] = {
      "hop.slip{}:step{y = 0.5, vx = 2.5, alpha = %s}",
      "hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = %s}",
      "hop.slip{}:apex_map{y = 0.5, alpha = %s, E = 40}",
      "hop.leg{}:posture{alpha = %s, l = 0.3}",
      "hop.deadbeat{model = hop.slip{}, alpha_max = %s}",
      "hop.sweep{model = hop.slip{}, alpha = {%s}, k = 4000, E = 35, y = hop.range(0.3, 0.6, 3)}",
  };
  for (const char* call : calls) {
    char chunk[256];
    std::snprintf(chunk, sizeof chunk, call, "math.pi / 2");
    EXPECT_NE(error_of(chunk).find("must be in (-pi/2, pi/2), got 1.5708"),
              std::string::npos)
        << chunk << ": " << error_of(chunk);
  }
}

}  // namespace
}  // namespace hoplab::lua
