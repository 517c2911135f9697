#include "hoplab/analysis/grid_rule.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The nearest grid value, or none beyond half a spacing past either end.
AxisCells nearest(const std::vector<double>& axis, double value) {
  const std::size_t n = axis.size();
  if (n == 1) return value == axis[0] ? AxisCells{0, 1} : AxisCells{};
  const double below = axis[0] - 0.5 * (axis[1] - axis[0]);
  const double above = axis[n - 1] + 0.5 * (axis[n - 1] - axis[n - 2]);
  if (!(value >= below && value <= above)) return {};
  // The first grid value >= value; the cell is it or the one before, by the midpoint.
  std::size_t i =
      static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), value) - axis.begin());
  if (i == n) return {n - 1, 1};
  if (i == 0) return {0, 1};
  const double midpoint = 0.5 * (axis[i - 1] + axis[i]);
  return {value <= midpoint ? i - 1 : i, 1};
}

// The grid values bracketing the value (one when it lies on a grid value), or none outside.
AxisCells bracket(const std::vector<double>& axis, double value) {
  const std::size_t n = axis.size();
  // On grid value i: within 1e-9 of the smaller spacing beside it.
  auto on = [&](std::size_t i) {
    double spacing = n == 1 ? 0.0 : INFINITY;
    if (i > 0) spacing = axis[i] - axis[i - 1];
    if (i + 1 < n) spacing = std::min(spacing, axis[i + 1] - axis[i]);
    return std::abs(value - axis[i]) <= 1e-9 * spacing;
  };
  if (on(0)) return {0, 1};
  if (on(n - 1)) return {n - 1, 1};
  if (!(value > axis[0] && value < axis[n - 1])) return {};
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), value) -
                                                 axis.begin());  // axis[i-1] <= v < axis[i]
  if (on(i - 1)) return {i - 1, 1};
  if (on(i)) return {i, 1};
  return {i - 1, 2};
}

}  // namespace

GridRule grid_rule_from_name(const std::string& name) {
  if (name == "next_cell") return GridRule::next_cell;
  if (name == "conservative") return GridRule::conservative;
  if (name == "vibly") return GridRule::vibly;
  throw InputError("rule", "\"next_cell\", \"conservative\" or \"vibly\"", "\"" + name + "\"");
}

const char* grid_rule_name(GridRule rule) {
  switch (rule) {
    case GridRule::next_cell:
      return "next_cell";
    case GridRule::conservative:
      return "conservative";
    case GridRule::vibly:
      return "vibly";
  }
  return "next_cell";
}

AxisCells axis_cells(const std::vector<double>& axis, double value, GridRule rule) {
  if (axis.empty() || !std::isfinite(value)) return {};
  if (rule == GridRule::next_cell) return nearest(axis, value);
  if (rule == GridRule::vibly && value > axis.back()) return {axis.size() - 1, 1};
  return bracket(axis, value);
}

Landing landing_of(const StateGrid& grid, const std::array<double, 2>& coordinates, GridRule rule) {
  Landing landing;
  const AxisCells a = axis_cells(grid.first, coordinates[0], rule);
  if (grid.axes() == 1) {
    for (std::uint8_t i = 0; i < a.count; ++i)
      landing.cells[landing.count++] = static_cast<std::uint32_t>(a.first + i);
    return landing;
  }
  const AxisCells b = axis_cells(grid.speed, coordinates[1], rule);
  for (std::uint8_t i = 0; i < a.count; ++i)
    for (std::uint8_t j = 0; j < b.count; ++j)
      landing.cells[landing.count++] =
          static_cast<std::uint32_t>((a.first + i) * grid.speed.size() + b.first + j);
  return landing;
}

LandingTable landing_table(const StateActionMap& map, GridRule rule) {
  LandingTable table;
  table.states = map.state_count();
  table.actions = map.action_count();
  table.disturbances = map.disturbance_count();
  table.landings.resize(table.states * table.actions * table.disturbances);
  std::size_t i = 0;
  for (std::size_t s = 0; s < table.states; ++s)
    for (std::size_t a = 0; a < table.actions; ++a)
      for (std::size_t d = 0; d < table.disturbances; ++d, ++i) {
        const Transition& t = map.at(s, a, d);
        if (t.ok()) table.landings[i] = landing_of(map.states(), map.next_coordinates(t), rule);
      }
  return table;
}

}  // namespace hoplab
