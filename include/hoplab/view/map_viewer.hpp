#pragma once
// The map viewer: any Trace with two grid columns (x, y) and a value column (a sweep, a
// stability map, later a viability map) shown as an image of cells in one self-contained HTML
// file. Hovering a cell lists every row of it (all columns, with units); clicking a cell that
// has a run animates that run in a run viewer under the map (animation.hpp).
//
// The grid is the distinct finite values of x and of y, sorted (an uneven grid is fine). A cell
// is coloured by the value of its representative row: its first row with a finite value (a
// sweep cell holds one row per fixed point), or its first row; cells without a finite value are
// grey. Columns in rad are shown in deg on the axes and the colour bar.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/core/trace.hpp"
#include "hoplab/view/animation.hpp"
#include "hoplab/view/run_scene.hpp"

namespace hoplab {

struct MapCell {
  std::size_t ix = 0, iy = 0;
  std::vector<std::size_t> rows;              // the trace rows in this cell
  std::optional<std::size_t> representative;  // the row that colours it (none: empty cell)
};

struct MapGrid {
  std::vector<double> x, y;    // grid values, ascending (trace units)
  std::vector<MapCell> cells;  // nx * ny, index iy * nx + ix
  std::size_t cell_index(std::size_t ix, std::size_t iy) const { return iy * x.size() + ix; }
};

// InputError("trace" | "x" | "y" | "color", ...) for a trace without rows, a name that is not a
// column, no row with finite x and y, or more than 1e6 cells.
MapGrid map_grid(const Trace& trace, const std::string& x, const std::string& y,
                 const std::string& color);

struct MapInput {
  const Trace* trace = nullptr;
  std::string x, y, color;  // column names
  std::string title;
  // One entry per grid cell (the grid's order), or empty for a map without runs; a cell's run
  // is drawn like any run (its traces must outlive the call).
  std::vector<std::optional<RunInput>> runs;
};

struct MapOptions {
  int width = 760, height = 520;          // pixels of the map
  AnimationOptions run;                   // the cell runs' viewer (its speed and size)
  SceneOptions run_scene{1.0 / 60, 300};  // cell runs are decimated harder than a single run
};

std::string map_viewer(const MapInput& input, const MapGrid& grid, const MapOptions& options);

// InputError("out", ...) unless `path` ends in .html or .htm.
void check_map_extension(const std::string& path);

// Checks the path (the extension, and animation.hpp's check_output_path) before any work, then
// writes the page atomically.
void write_map_viewer(const MapInput& input, const MapOptions& options, const std::string& path);

}  // namespace hoplab
