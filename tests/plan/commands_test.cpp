#include "hoplab/plan/commands.hpp"

#include <gtest/gtest.h>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

TEST(CommandSequence, HeightHoldsEnergyChangeAppliesOnce) {
  // Fig. 4: apex 0.5 m at 2.5 m/s, then +11.5 J at the fourth stance.
  CommandSequence commands({{1, 0.5, 2.5, {}}, {4, {}, {}, 11.5}});
  const double m = 5.4, g = 9.81;
  const double E = m * g * 0.5 + 0.5 * m * 2.5 * 2.5;
  for (int hop = 1; hop <= 6; ++hop) {
    HopTarget t = commands.target(hop, E, m, g);
    EXPECT_EQ(t.y, 0.5);
    EXPECT_NEAR(t.dE, hop == 4 ? 11.5 : 0.0, 1e-12) << hop;
  }
  // A target speed asks for the energy that reaches it.
  CommandSequence faster({{1, 0.5, {}, {}}, {2, {}, 3.0, {}}});
  EXPECT_NEAR(faster.target(2, E, m, g).dE, 0.5 * m * (9.0 - 6.25), 1e-12);
}

TEST(CommandSequence, BadInput) {
  EXPECT_THROW(CommandSequence({}), InputError);
  EXPECT_THROW(CommandSequence({{1, {}, 2.5, {}}}), InputError);  // no y first
  EXPECT_THROW(CommandSequence({{2, 0.5, {}, {}}}), InputError);  // must start at hop 1
  EXPECT_THROW(CommandSequence({{1, 0.5, {}, {}}, {3, 0.4, {}, {}}, {3, 0.4, {}, {}}}), InputError);
  EXPECT_THROW(CommandSequence({{1, 0.5, 2.5, 1.0}}), InputError);  // vx and dE
  EXPECT_THROW(CommandSequence({{1, -0.5, {}, {}}}), InputError);
  try {
    CommandSequence({{1, 0.5, {}, {}}, {1, {}, {}, 2.0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "commands[2].hop must be > 1 (ascending), got 1");
  }
}

}  // namespace
}  // namespace hoplab
