// The kernel iteration on maps whose kernel is known by hand, against a plain fixed-point
// iteration written here (on random maps too), and its invariance: every kernel state keeps an
// action into the kernel, no other state has one, and the order of the actions does not matter.
#include "hoplab/analysis/viability_kernel.hpp"

#include <gtest/gtest.h>

#include <random>

#include "analysis/hand_map.hpp"

namespace hoplab {
namespace {

using test::hand_map;
using test::heights;

// States 1..10. Action 0 climbs one state (from 10 off the grid), action 1 drops four (a fall
// from 4 and below); from state 3 action 0 falls too. 6 -> 7 -> 8 -> 9 -> 10 -> 6 is a cycle,
// 4 and 5 climb into it, 3 has no step, 2 leads only to 3, 1 only to 2.
StateActionMap trap_map() {
  return hand_map(heights(10), 2, [](double y, std::size_t a, double) -> std::optional<double> {
    if (a == 0) return y == 3 ? std::nullopt : std::optional<double>(y + 1);
    return y > 4 ? std::optional<double>(y - 4) : std::nullopt;
  });
}

const std::vector<std::size_t> nominal = {0};

std::vector<char> flags(std::initializer_list<int> values) {
  return std::vector<char>(values.begin(), values.end());
}

// The iteration as the literature writes it: K_{n+1} = {x in K_n : some action lands in K_n},
// counting rounds up to the one that changes nothing.
Kernel plain_iteration(const LandingTable& table, const std::vector<std::size_t>& ds) {
  Kernel k;
  k.inside.assign(table.states, 1);
  for (k.iterations = 1;; ++k.iterations) {
    std::vector<char> next(table.states, 0);
    for (std::size_t s = 0; s < table.states; ++s) {
      if (!k.inside[s]) continue;
      for (std::size_t a = 0; a < table.actions && !next[s]; ++a) {
        bool all = true;
        for (std::size_t d : ds) {
          const Landing& l = table.at(s, a, d);
          all = all && l.count > 0;
          for (int i = 0; i < l.count; ++i) all = all && k.inside[l.cells[i]];
        }
        next[s] = all;
      }
    }
    if (next == k.inside) break;
    k.inside = next;
  }
  k.size = std::size_t(std::count(k.inside.begin(), k.inside.end(), 1));
  return k;
}

TEST(ViabilityKernel, TrapMapKernelIsStatesFourToTen) {
  const LandingTable table = landing_table(trap_map(), GridRule::next_cell);
  const Kernel k = viability_kernel(table, nominal);
  EXPECT_EQ(k.inside, flags({0, 0, 0, 1, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(k.size, 7u);
}

TEST(ViabilityKernel, TrapMapTakesFourRounds) {
  // Round 1 removes 3, round 2 removes 2, round 3 removes 1, round 4 changes nothing.
  const LandingTable table = landing_table(trap_map(), GridRule::next_cell);
  EXPECT_EQ(viability_kernel(table, nominal).iterations, 4);
}

TEST(ViabilityKernel, ViablePairsAreTheActionsIntoTheKernel) {
  const LandingTable table = landing_table(trap_map(), GridRule::next_cell);
  const std::vector<char> viable =
      pairs_into(table, viability_kernel(table, nominal).inside, nominal);
  // (state, action) pairs state-major: 4 climbs; 5 climbs, drops to 1 (not viable); 8 drops to
  // 4; 10 climbs off the grid and drops to 6.
  EXPECT_EQ(viable, flags({0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 1, 1, 1, 0, 1}));
}

TEST(ViabilityKernel, EveryStateWithAViableActionIsInTheKernelAndNoOther) {
  const LandingTable table = landing_table(trap_map(), GridRule::next_cell);
  const Kernel k = viability_kernel(table, nominal);
  const std::vector<char> viable = pairs_into(table, k.inside, nominal);
  for (std::size_t s = 0; s < table.states; ++s) {
    bool any = false;
    for (std::size_t a = 0; a < table.actions; ++a) any = any || viable[s * table.actions + a];
    EXPECT_EQ(any, bool(k.inside[s])) << "state " << s + 1;
  }
}

TEST(ViabilityKernel, ConservativeRuleRefusesADriftThatNextCellRoundsAway) {
  // Each state goes 0.4 up: next_cell keeps it in place; conservative also needs the state above,
  // and the top one leaves the grid, so every state falls out one after the other.
  const StateActionMap drift =
      hand_map(heights(5), 1, [](double y, std::size_t, double) { return y + 0.4; });
  const Kernel next = viability_kernel(landing_table(drift, GridRule::next_cell), nominal);
  const Kernel conservative =
      viability_kernel(landing_table(drift, GridRule::conservative), nominal);
  EXPECT_EQ(next.size, 5u);
  EXPECT_EQ(conservative.size, 0u);
  EXPECT_EQ(conservative.iterations, 6);
}

TEST(ViabilityKernel, OrderOfTheActionsDoesNotMatter) {
  const StateActionMap swapped =
      hand_map(heights(10), 2, [](double y, std::size_t a, double) -> std::optional<double> {
        if (a == 1) return y == 3 ? std::nullopt : std::optional<double>(y + 1);
        return y > 4 ? std::optional<double>(y - 4) : std::nullopt;
      });
  EXPECT_EQ(viability_kernel(landing_table(swapped, GridRule::next_cell), nominal).inside,
            viability_kernel(landing_table(trap_map(), GridRule::next_cell), nominal).inside);
}

TEST(ViabilityKernel, NoStatesNoActionsGiveAnEmptyKernel) {
  LandingTable table;
  table.states = 3;
  table.actions = 2;
  table.disturbances = 1;
  table.landings.resize(6);  // every step failed
  const Kernel k = viability_kernel(table, nominal);
  EXPECT_EQ(k.size, 0u);
  EXPECT_EQ(k.iterations, 2);
}

// Random tables: up to four cells a landing, some failed, three disturbances.
LandingTable random_table(std::mt19937& rng, std::size_t states, std::size_t actions) {
  LandingTable t;
  t.states = states;
  t.actions = actions;
  t.disturbances = 3;
  t.landings.resize(states * actions * 3);
  std::uniform_int_distribution<int> count(0, 4), cell(0, int(states) - 1);
  std::bernoulli_distribution fails(0.25);
  for (Landing& l : t.landings) {
    l.count = fails(rng) ? 0 : std::uint8_t(count(rng));
    for (int i = 0; i < l.count; ++i) l.cells[i] = std::uint32_t(cell(rng));
  }
  return t;
}

TEST(ViabilityKernel, EqualsThePlainIterationOnRandomMaps) {
  std::mt19937 rng(7);
  int nonempty = 0, partial = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const LandingTable table = random_table(rng, 30, 1 + trial % 4);
    for (const auto& ds : {std::vector<std::size_t>{1}, std::vector<std::size_t>{0, 1, 2}}) {
      const Kernel fast = viability_kernel(table, ds);
      const Kernel plain = plain_iteration(table, ds);
      ASSERT_EQ(fast.inside, plain.inside) << "trial " << trial;
      ASSERT_EQ(fast.size, plain.size);
      ASSERT_EQ(fast.iterations, plain.iterations) << "trial " << trial;
      nonempty += fast.size > 0;
      partial += fast.size > 0 && fast.size < table.states;
    }
  }
  // The trials cover empty, partial and full kernels.
  EXPECT_GT(nonempty, 50);
  EXPECT_GT(partial, 20);
}

TEST(ViabilityKernel, MoreDisturbancesNeverGrowTheKernel) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const LandingTable table = random_table(rng, 25, 3);
    const Kernel one = viability_kernel(table, {1});
    const Kernel all = viability_kernel(table, {0, 1, 2});
    for (std::size_t s = 0; s < table.states; ++s) EXPECT_LE(all.inside[s], one.inside[s]);
  }
}

}  // namespace
}  // namespace hoplab
