// The two rules that put a next state on the grid, at the values that decide them: midpoints,
// the grid's ends, values on a grid point, and the four cells of a two-axis state.
#include "hoplab/analysis/grid_rule.hpp"

#include <gtest/gtest.h>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

const std::vector<double> axis = {1.0, 2.0, 4.0};  // uneven: cells [0.5, 1.5], (1.5, 3], (3, 5]

AxisCells next(double v) {
  return axis_cells(axis, v, GridRule::next_cell);
}
AxisCells bracket(double v) {
  return axis_cells(axis, v, GridRule::conservative);
}

TEST(GridRule, NextCellIsTheNearestValueWithMidpointsGoingDown) {
  EXPECT_EQ(next(1.49).first, 0u);
  EXPECT_EQ(next(1.5).first, 0u);  // on the midpoint: the lower cell
  EXPECT_EQ(next(1.51).first, 1u);
  EXPECT_EQ(next(3.0).first, 1u);
  EXPECT_EQ(next(3.01).first, 2u);
  EXPECT_EQ(next(2.0).count, 1);
}

TEST(GridRule, NextCellReachesHalfASpacingBeyondTheEnds) {
  EXPECT_EQ(next(0.5).count, 1);  // 1 - (2 - 1) / 2
  EXPECT_EQ(next(0.4999).count, 0);
  EXPECT_EQ(next(5.0).count, 1);  // 4 + (4 - 2) / 2
  EXPECT_EQ(next(5.0001).count, 0);
  EXPECT_EQ(next(NAN).count, 0);
}

TEST(GridRule, ConservativeTakesBothBracketingValues) {
  EXPECT_EQ(bracket(1.2).first, 0u);
  EXPECT_EQ(bracket(1.2).count, 2);
  EXPECT_EQ(bracket(3.9).first, 1u);
  EXPECT_EQ(bracket(3.9).count, 2);
}

TEST(GridRule, ConservativeTakesOneValueOnAGridPoint) {
  EXPECT_EQ(bracket(2.0 + 1e-12).count, 1);
  EXPECT_EQ(bracket(2.0 + 1e-12).first, 1u);
  EXPECT_EQ(bracket(4.0).first, 2u);
  EXPECT_EQ(bracket(1.0 - 1e-12).count, 1);
  EXPECT_EQ(bracket(2.0 + 1e-6).count, 2);
}

TEST(GridRule, ConservativeIsOffTheGridBeyondTheEndValues) {
  EXPECT_EQ(bracket(0.99).count, 0);
  EXPECT_EQ(bracket(4.01).count, 0);
}

TEST(GridRule, TwoAxesLandOnTheProductOfTheAxisCells) {
  StateGrid grid;
  grid.kind = StateKind::height_speed;
  grid.first = {1, 2, 3};
  grid.speed = {10, 20};
  const Landing four = landing_of(grid, {1.5 + 0.2, 12}, GridRule::conservative);
  ASSERT_EQ(four.count, 4);
  // (y index, vx index) -> y index * 2 + vx index: (0, 0), (0, 1), (1, 0), (1, 1)
  EXPECT_EQ(four.cells[0], 0u * 2 + 0);
  EXPECT_EQ(four.cells[1], 0u * 2 + 1);
  EXPECT_EQ(four.cells[2], 1u * 2 + 0);
  EXPECT_EQ(four.cells[3], 1u * 2 + 1);
  const Landing one = landing_of(grid, {2.9, 19}, GridRule::next_cell);
  ASSERT_EQ(one.count, 1);
  EXPECT_EQ(one.cells[0], 2u * 2 + 1);
  EXPECT_EQ(landing_of(grid, {2.9, 26}, GridRule::next_cell).count, 0);
}

TEST(GridRule, NamesAreCheckedAndReadBack) {
  EXPECT_EQ(grid_rule_from_name("conservative"), GridRule::conservative);
  EXPECT_STREQ(grid_rule_name(grid_rule_from_name("next_cell")), "next_cell");
  try {
    grid_rule_from_name("nearest");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "rule must be \"next_cell\" or \"conservative\", got \"nearest\"");
  }
}

}  // namespace
}  // namespace hoplab
