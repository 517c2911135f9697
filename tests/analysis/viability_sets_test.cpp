// Measures, capture sets and terrain robustness on hand-built maps whose answers are counted
// by hand in the comments.
#include <gtest/gtest.h>

#include <cstring>

#include "analysis/hand_map.hpp"
#include "hoplab/analysis/capture_sets.hpp"
#include "hoplab/analysis/terrain_robustness.hpp"
#include "hoplab/analysis/viability.hpp"
#include "hoplab/analysis/viability_measure.hpp"
#include "hoplab/analysis/viability_trace.hpp"
#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

using test::hand_map;
using test::heights;

// The trap map of viability_kernel_test: kernel 4..10; action 0 climbs one state (3 falls, 10
// leaves the grid), action 1 drops four (falls from 4 and below).
StateActionMap trap_map() {
  return hand_map(heights(10), 2, [](double y, std::size_t a, double) -> std::optional<double> {
    if (a == 0) return y == 3 ? std::nullopt : std::optional<double>(y + 1);
    return y > 4 ? std::optional<double>(y - 4) : std::nullopt;
  });
}

TEST(ViabilityMeasure, FractionOfViableActions) {
  const ViabilityResult r = analyze_viability(trap_map(), {});
  // 1-3 none; 4-7 only the climb (the drop falls or lands below 4); 8, 9 both; 10 the drop.
  const std::vector<double> expected = {0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 0.5};
  EXPECT_EQ(r.measure.measure, expected);
}

TEST(ViabilityMeasure, NextMeasureIsTheMeasureOfTheStateReached) {
  const ViabilityResult r = analyze_viability(trap_map(), {});
  // State 8: the climb reaches 9 (measure 1), the drop 4 (0.5); state 10's drop reaches 6.
  EXPECT_EQ(r.measure.next_measure[7 * 2 + 0], 1.0);
  EXPECT_EQ(r.measure.next_measure[7 * 2 + 1], 0.5);
  EXPECT_EQ(r.measure.next_measure[9 * 2 + 0], 0.0);  // off the grid
  EXPECT_EQ(r.measure.next_measure[9 * 2 + 1], 0.5);
}

TEST(ViabilityMeasure, WeightedMeasureAveragesOverTheActions) {
  const ViabilityResult r = analyze_viability(trap_map(), {});
  EXPECT_EQ(r.measure.weighted_measure[7], (1.0 + 0.5) / 2);  // state 8
  EXPECT_EQ(r.measure.weighted_measure[9], (0.0 + 0.5) / 2);  // state 10
  EXPECT_EQ(r.measure.weighted_measure[6], (1.0 + 0.0) / 2);  // state 7 climbs to 8
  EXPECT_EQ(r.measure.weighted_measure[0], 0.0);
}

TEST(CaptureSets, StepsToTheTopStateByClimbing) {
  ViabilitySettings settings;
  settings.target = std::array<double, 2>{10.0, 0.0};
  settings.capture_steps = 10;
  const ViabilityResult r = analyze_viability(trap_map(), settings);
  // 4 climbs six times; 3 cannot step, so 1, 2 and 3 never arrive.
  const std::vector<int> expected = {-1, -1, -1, 6, 5, 4, 3, 2, 1, 0};
  EXPECT_EQ(r.capture, expected);
}

TEST(CaptureSets, StatesBeyondNStepsAreNotCaptured) {
  const LandingTable table = landing_table(trap_map(), GridRule::next_cell);
  std::vector<char> target(10, 0);
  target[9] = 1;
  const std::vector<int> steps = capture_steps(table, 0, target, 3);
  const std::vector<int> expected = {-1, -1, -1, -1, -1, -1, 3, 2, 1, 0};
  EXPECT_EQ(steps, expected);
}

TEST(CaptureSets, OneStepSetIsWhereADeadBeatStepExists) {
  // Target state 6: reached in one step from 5 (climb) and 10 (drop four).
  const LandingTable table = landing_table(trap_map(), GridRule::next_cell);
  std::vector<char> target(10, 0);
  target[5] = 1;
  const std::vector<int> steps = capture_steps(table, 0, target, 1);
  const std::vector<int> expected = {-1, -1, -1, -1, 1, 0, -1, -1, -1, 1};
  EXPECT_EQ(steps, expected);
}

TEST(CaptureSets, ATargetOffTheGridIsAnError) {
  ViabilitySettings settings;
  settings.target = std::array<double, 2>{12.0, 0.0};
  try {
    analyze_viability(trap_map(), settings);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "target must be an apex on the state grid, got {12}, which lands on no cell");
  }
}

// Five states, two actions, ground offsets -2..2 cm. Action 0 stays put except: state 2 falls at
// -2 cm, state 3 falls at +2 cm, state 4 lands on state 2 at +2 cm. Action 1 stays put on the
// nominal ground and falls on every other, except state 3, where it stays put throughout, and
// state 2, where it stays put at +-2 cm but falls at +-1 cm.
const std::vector<double> offsets = {-0.02, -0.01, 0.0, 0.01, 0.02};

StateActionMap disturbed_map() {
  return hand_map(
      heights(5), 2,
      [](double y, std::size_t a, double d) -> std::optional<double> {
        const bool up2 = d > 0.015, down2 = d < -0.015;
        if (a == 0) {
          if ((y == 2 && down2) || (y == 3 && up2)) return std::nullopt;
          return y == 4 && up2 ? 2.0 : y;
        }
        if (d == 0 || y == 3 || (y == 2 && (up2 || down2))) return y;
        return std::nullopt;
      },
      offsets);
}

TEST(TerrainRobustness, PairRangesAreTheContiguousDisturbancesTolerated) {
  const ViabilityResult r = analyze_viability(disturbed_map(), {});
  const auto& pair = r.robustness.pairs;
  EXPECT_EQ(pair[1 * 2 + 0].lower, -0.01);  // state 2, action 0
  EXPECT_EQ(pair[1 * 2 + 0].upper, 0.02);
  EXPECT_EQ(pair[1 * 2 + 0].margin, 0.01);
  EXPECT_EQ(pair[1 * 2 + 1].lower, 0.0);  // state 2, action 1: +-2 cm alone is no range
  EXPECT_EQ(pair[1 * 2 + 1].upper, 0.0);
  EXPECT_EQ(pair[1 * 2 + 1].margin, 0.0);
  EXPECT_EQ(pair[2 * 2 + 0].upper, 0.01);  // state 3, action 0
  EXPECT_EQ(pair[2 * 2 + 0].margin, 0.01);
  EXPECT_EQ(pair[2 * 2 + 1].margin, 0.02);
}

TEST(TerrainRobustness, StateRangeIsItsBestAction) {
  const ViabilityResult r = analyze_viability(disturbed_map(), {});
  const auto& state = r.robustness.states;
  EXPECT_EQ(state[1].margin, 0.01);
  EXPECT_EQ(state[1].lower, -0.01);
  EXPECT_EQ(state[2].margin, 0.02);  // action 1
  EXPECT_EQ(state[2].lower, -0.02);
  EXPECT_EQ(state[3].margin, 0.02);  // state 4 lands on state 2, which is in the kernel
  EXPECT_EQ(state[0].margin, 0.02);
}

TEST(TerrainRobustness, RobustSetsCountPairsAndStatesPerRange) {
  const ViabilityResult r = analyze_viability(disturbed_map(), {});
  ASSERT_EQ(r.robustness.sets.size(), 2u);
  EXPECT_EQ(r.robustness.sets[0].range, 0.01);
  EXPECT_EQ(r.robustness.sets[0].pairs, 6u);  // action 0 of all five, action 1 of state 3
  EXPECT_EQ(r.robustness.sets[0].states, 5u);
  EXPECT_EQ(r.robustness.sets[1].range, 0.02);
  EXPECT_EQ(r.robustness.sets[1].pairs, 4u);  // action 0 of 1, 4, 5; action 1 of 3
  EXPECT_EQ(r.robustness.sets[1].states, 4u);
}

TEST(TerrainRobustness, RobustKernelNeedsToleranceAtEveryStance) {
  const ViabilityResult r = analyze_viability(disturbed_map(), {});
  // +-1 cm: every state holds with action 0. +-2 cm: state 2 cannot (action 0 falls at -2 cm,
  // action 1 at +-1 cm), and state 4 then cannot either: at +2 cm it lands on state 2.
  EXPECT_EQ(r.robustness.sets[0].kernel.size, 5u);
  const std::vector<char> expected = {1, 0, 1, 0, 1};
  EXPECT_EQ(r.robustness.sets[1].kernel.inside, expected);
}

TEST(TerrainRobustness, NotViableOnTheNominalGroundIsNaN) {
  const ViabilityResult r = analyze_viability(trap_map(), {});
  EXPECT_TRUE(std::isnan(r.robustness.pairs[0].margin));
  EXPECT_TRUE(std::isnan(r.robustness.states[0].lower));
  EXPECT_EQ(r.robustness.states[5].margin, 0.0);  // viable, but no disturbance on this grid
  EXPECT_TRUE(r.robustness.sets.empty());
}

TEST(ViabilityTrace, PairRowsCarryTheOutcomeOfEachStep) {
  const StateActionMap map = trap_map();
  const Trace pairs = viability_pair_trace(map, analyze_viability(map, {}));
  const std::vector<std::string> names = {"state",      "y",      "vx",          "E",
                                          "alpha",      "y_next", "vx_next",     "failure",
                                          "next_state", "viable", "next_measure"};
  EXPECT_EQ(pairs.names(), names);
  EXPECT_EQ(pairs.units()[5], "m");
  ASSERT_EQ(pairs.row_count(), 20u);
  const auto& failure = pairs.column("failure");
  EXPECT_EQ(failure[2 * 2 + 0], static_cast<double>(Failure::fall));  // state 3 climbs: falls
  EXPECT_EQ(failure[9 * 2 + 0], kOffGrid);                            // 10 climbs off the grid
  EXPECT_EQ(failure[7 * 2 + 1], 0.0);
  EXPECT_EQ(pairs.column("next_state")[7 * 2 + 1], 4.0);  // 8 drops to 4
  EXPECT_TRUE(std::isnan(pairs.column("next_state")[9 * 2 + 0]));
  EXPECT_EQ(pairs.column("viable")[7 * 2 + 1], 1.0);
}

TEST(ViabilityTrace, StateRowsCountViableActions) {
  const StateActionMap map = trap_map();
  const Trace states = viability_state_trace(map, analyze_viability(map, {}));
  EXPECT_EQ(states.column("in_kernel"), (std::vector<double>{0, 0, 0, 1, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(states.column("viable_actions"), (std::vector<double>{0, 0, 0, 1, 1, 1, 1, 2, 2, 1}));
  EXPECT_FALSE(states.find("robust_margin"));  // no disturbances besides 0
}

TEST(ViabilityTrace, DisturbancesAddTheRobustColumns) {
  const StateActionMap map = disturbed_map();
  const ViabilityResult r = analyze_viability(map, {});
  const Trace pairs = viability_pair_trace(map, r);
  const Trace states = viability_state_trace(map, r);
  EXPECT_EQ(pairs.column("robust_upper")[1 * 2 + 0], 0.02);  // state 2, action 0
  EXPECT_EQ(states.column("robust_margin")[2], 0.02);
  EXPECT_EQ(states.units()[*states.find("robust_lower")], "m");
}

// The pair rows filled on several threads (each its own states) are those of one thread, and
// the expected ones land where one thread puts them.
TEST(ViabilityTrace, PairRowsAreTheSameOnAnyNumberOfThreads) {
  const StateActionMap map = disturbed_map();
  const ViabilityResult r = analyze_viability(map, {});
  const Trace one = viability_pair_trace(map, r, 1);
  for (int workers : {2, 3, 64}) {
    SCOPED_TRACE(workers);
    const Trace many = viability_pair_trace(map, r, workers);
    ASSERT_EQ(many.names(), one.names());
    for (std::size_t c = 0; c < one.column_count(); ++c) {
      ASSERT_EQ(many.column(c).size(), one.column(c).size());
      EXPECT_EQ(std::memcmp(many.column(c).data(), one.column(c).data(),
                            one.column(c).size() * sizeof(double)),
                0)
          << one.names()[c];
    }
    EXPECT_EQ(many.column("robust_upper")[1 * 2 + 0], 0.02);  // state 2, action 0
    EXPECT_EQ(many.column("state")[3 * 2 + 1], 4.0);          // state 4, action 1
  }
}

TEST(ViabilityTrace, OutcomeNamesCoverTheCodesThatOccur) {
  const StateActionMap map = trap_map();
  const auto names = outcome_names(map, analyze_viability(map, {}));
  const std::map<int, std::string> expected = {
      {kOffGrid, "off_grid"}, {0, "none"}, {static_cast<int>(Failure::fall), "fall"}};
  EXPECT_EQ(names, expected);
}

}  // namespace
}  // namespace hoplab
