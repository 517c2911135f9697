#pragma once
// How a next state, which lies anywhere, lands on the grid of states. Three rules:
//
// - next_cell: the cell of the nearest grid value on each axis. Each grid value owns the
//   interval up to the midpoints with its neighbours (half a spacing beyond each end of the
//   grid); a value on a midpoint belongs to the lower cell. A next state beyond the end cells
//   is off the grid.
// - conservative: every cell the next state's neighbourhood touches, that is the grid values
//   that bracket it on each axis (two on each axis, up to four cells; one where it lies on a
//   grid value, within 1e-9 of the spacing). It is in a set only when all of them are, so it
//   never credits a state to the set on the strength of a neighbour. A next state outside
//   [first, last] on an axis is off the grid.
// - vibly: the rule of the vibly toolbox: as conservative, but a next state above the last grid
//   value on an axis lands on that value (vibly's digitising clips it there) instead of off the
//   grid; below the first it is still off. On vibly's own demo grid this is the whole
//   difference from conservative.
//
// A landing is off the grid, or a failed step, when it holds no cell.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hoplab/analysis/state_action_map.hpp"
#include "hoplab/analysis/viability_grid.hpp"

namespace hoplab {

enum class GridRule { next_cell, conservative, vibly };
// "next_cell" | "conservative" | "vibly"; InputError("rule", ...) otherwise.
GridRule grid_rule_from_name(const std::string& name);
const char* grid_rule_name(GridRule rule);

// The grid values a coordinate lands on along one ascending axis: `count` (0, 1 or 2) of them
// from index `first`.
struct AxisCells {
  std::size_t first = 0;
  std::uint8_t count = 0;
};
AxisCells axis_cells(const std::vector<double>& axis, double value, GridRule rule);

// The states (flat indices) a transition lands in; none for a failed step or off the grid.
struct Landing {
  std::array<std::uint32_t, 4> cells{};
  std::uint8_t count = 0;
};
Landing landing_of(const StateGrid& grid, const std::array<double, 2>& coordinates, GridRule rule);
// True when the landing holds cells and every one of them is in `set` (one flag per state).
inline bool lands_in(const Landing& landing, const std::vector<char>& set) {
  if (landing.count == 0) return false;
  for (std::uint8_t i = 0; i < landing.count; ++i)
    if (!set[landing.cells[i]]) return false;
  return true;
}

// The landings of every transition of a map, in its order: the graph the kernel iteration,
// the measures, the capture sets and the robustness work on.
struct LandingTable {
  std::size_t states = 0, actions = 0, disturbances = 0;
  std::vector<Landing> landings;  // ((state * actions) + action) * disturbances + disturbance
  const Landing& at(std::size_t state, std::size_t action, std::size_t disturbance) const {
    return landings[(state * actions + action) * disturbances + disturbance];
  }
};
LandingTable landing_table(const StateActionMap& map, GridRule rule);

}  // namespace hoplab
