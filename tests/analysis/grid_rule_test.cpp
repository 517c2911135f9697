// The two rules that put a next state on the grid, at the values that decide them: midpoints,
// the grid's ends, values on a grid point, and the four cells of a two-axis state.
#include "hoplab/analysis/grid_rule.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// vibly's rule, written here from its definition by brute force over the grid values: the
// values within 1e-9 of a spacing of the next state, else the two around it, else (above the
// last) the last; nothing below the first. Pair for pair against axis_cells.
std::vector<std::size_t> vibly_by_hand(const std::vector<double>& values, double v) {
  std::vector<std::size_t> on, around;
  for (std::size_t i = 0; i < values.size(); ++i) {
    double spacing = INFINITY;
    if (i > 0) spacing = values[i] - values[i - 1];
    if (i + 1 < values.size()) spacing = std::min(spacing, values[i + 1] - values[i]);
    if (std::abs(v - values[i]) <= 1e-9 * spacing) on.push_back(i);
    if (i + 1 < values.size() && values[i] < v && v < values[i + 1]) around = {i, i + 1};
  }
  if (!on.empty()) return {on.front()};
  if (!around.empty()) return around;
  if (v > values.back()) return {values.size() - 1};
  return {};
}

TEST(GridRule, ViblyIsConservativeWithTheTopClippedToTheLastValue) {
  const std::vector<double> grid = {0.1, 0.25, 0.3, 0.55, 0.6, 0.9};
  int checked = 0;
  for (double v = -0.2; v <= 1.4; v += 0.0125, ++checked) {
    for (double at : {v, grid[checked % grid.size()]}) {  // between values, and on them
      const AxisCells cells = axis_cells(grid, at, GridRule::vibly);
      std::vector<std::size_t> got;
      for (std::uint8_t i = 0; i < cells.count; ++i) got.push_back(cells.first + i);
      EXPECT_EQ(got, vibly_by_hand(grid, at)) << at;
      // It differs from conservative above the last value only.
      const AxisCells conservative = axis_cells(grid, at, GridRule::conservative);
      if (at <= grid.back())
        EXPECT_TRUE(conservative.count == cells.count && conservative.first == cells.first) << at;
      else
        EXPECT_EQ(conservative.count, 0) << at;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(grid_rule_from_name("vibly"), GridRule::vibly);
  EXPECT_STREQ(grid_rule_name(GridRule::vibly), "vibly");
  EXPECT_THROW(grid_rule_from_name("vibli"), InputError);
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
    EXPECT_STREQ(e.what(),
                 "rule must be \"next_cell\", \"conservative\" or \"vibly\", got \"nearest\"");
  }
}

}  // namespace
}  // namespace hoplab
