// The mistakes a new user makes (issue 24): a misspelt method or option key is named with the
// closest right one, and an unknown key is reported before the missing ones it was meant to be.
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using MistakesTest = LuaTest;

TEST_F(MistakesTest, AMisspeltMethodNamesTheClosestMethod) {
  // Before: "attempt to call a nil value (method 'fixed_point')".
  EXPECT_EQ(error_of("local s = hop.slip{}\ns:fixed_point{alpha = 0.3}"),
            "test:2: hop.Slip has no method or field 'fixed_point'; did you mean 'fixed_points'?");
  EXPECT_EQ(error_of("return hop.slip{}:setp{}"),
            "test:1: hop.Slip has no method or field 'setp'; did you mean 'step'?");
  EXPECT_EQ(error_of("return hop.slip{}.zzzz"),
            "test:1: hop.Slip has no method or field 'zzzz' (help(object) lists its methods)");
  // The right names and non-string keys behave as before.
  EXPECT_EQ(eval("return type(hop.slip{}.step)"), "function");
  EXPECT_EQ(eval("return hop.slip{}[1]"), "nil");
}

TEST_F(MistakesTest, UnknownKeysAreReportedBeforeMissingOnes) {
  // Before: "width must be given", then "max_height must be given"; step_width never named.
  EXPECT_EQ(error_of("hop.terrain.random_steps{step_width = 0.6, height = 0.06, length = 5}"),
            "test:1: hop.terrain.random_steps: unknown options height, step_width (known: seed, "
            "length, width, max_height, gaps)");
  EXPECT_EQ(error_of("hop.terrain.random_steps{widht = 0.6, length = 5}"),
            "test:1: hop.terrain.random_steps: unknown option widht; did you mean 'width'? "
            "(known: seed, length, width, max_height, gaps)");
  // A key that is no string is named too.
  EXPECT_EQ(error_of("hop.terrain.random_steps{0.6, length = 5}")
                .find("test:1: hop.terrain.random_steps: unknown option [1]"),
            0u);
}

}  // namespace
}  // namespace hoplab::lua
