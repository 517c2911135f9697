// The map viewer page: the grid of a trace, its cells' rows for hovering, and the cells' runs.
#include "hoplab/view/map_viewer.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "hoplab/core/atomic_file.hpp"
#include "hoplab/core/errors.hpp"
#include "scene_detail.hpp"
#include "scene_json.hpp"

namespace hoplab {
namespace {

constexpr std::size_t kMaxCells = 1000000;

std::size_t column_index(const Trace& trace, const std::string& name, const char* parameter) {
  auto index = trace.find(name);
  if (!index)
    throw InputError(parameter, "a column of the trace (" + detail::join(trace.names()) + ")",
                     "\"" + name + "\"");
  return *index;
}

std::vector<double> distinct_finite(const std::vector<double>& values) {
  std::vector<double> out;
  for (double v : values)
    if (std::isfinite(v)) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::size_t position(const std::vector<double>& sorted, double v) {
  return static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), v) -
                                  sorted.begin());
}

// A column's values and label in display units (rad in deg).
struct Shown {
  double scale = 1;
  std::string label;
};
Shown shown(const Trace& trace, std::size_t index) {
  Shown s{1, trace.names()[index]};
  std::string unit = trace.units()[index];
  if (unit == "rad") s.scale = 180 / M_PI, unit = "deg";
  if (!unit.empty()) s.label += " (" + unit + ")";
  return s;
}

std::vector<double> scaled(std::vector<double> values, double scale) {
  for (double& v : values) v *= scale;
  return values;
}

// Every row of each cell, all columns, for the hover text.
std::string rows_json(const Trace& trace, const MapGrid& grid) {
  std::string out = "[";
  for (std::size_t c = 0; c < grid.cells.size(); ++c) {
    out += c ? ",[" : "[";
    const auto& rows = grid.cells[c].rows;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::vector<double> values;
      for (std::size_t k = 0; k < trace.column_count(); ++k)
        values.push_back(trace.column(k)[rows[r]]);
      out += (r ? "," : "") + detail::json_significant(values, 6);
    }
    out += "]";
  }
  return out + "]";
}

std::string names_json(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? "," : "") + detail::json_string(names[i]);
  return out + "]";
}

// The cells' runs as scenes (JSON), and each cell's index into them (-1: none).
std::pair<std::string, std::vector<double>> runs_json(const MapInput& input,
                                                      const MapOptions& options,
                                                      const MapGrid& grid) {
  const std::size_t cells = grid.cells.size();
  std::string out = "[";
  std::vector<double> index(cells, -1);
  if (!input.runs.empty() && input.runs.size() != cells)
    throw std::logic_error("map_viewer: one run entry per grid cell expected");
  int count = 0;
  for (std::size_t c = 0; c < input.runs.size(); ++c) {
    if (!input.runs[c]) continue;
    RunScene scene;
    try {
      scene = build_run_scene(*input.runs[c], options.run_scene);
    } catch (const InputError& e) {  // say which cell's run it was
      const MapCell& cell = grid.cells[c];
      throw InputError("the run of the cell " + input.x + " = " + format_number(grid.x[cell.ix]) +
                       ", " + input.y + " = " + format_number(grid.y[cell.iy]) + ": " + e.what());
    }
    out += (count ? "," : "") + detail::run_json(scene, options.run);
    index[c] = count++;
  }
  return {out + "]", index};
}

}  // namespace

MapGrid map_grid(const Trace& trace, const std::string& x, const std::string& y,
                 const std::string& color) {
  if (trace.row_count() == 0) throw InputError("trace", "a trace with at least one row", "0 rows");
  const auto& xs = trace.column(column_index(trace, x, "x"));
  const auto& ys = trace.column(column_index(trace, y, "y"));
  const auto& values = trace.column(column_index(trace, color, "color"));
  MapGrid grid{distinct_finite(xs), distinct_finite(ys), {}};
  if (grid.x.empty() || grid.y.empty())
    throw InputError("trace", "a row with finite " + x + " and " + y, "none");
  if (static_cast<double>(grid.x.size()) * static_cast<double>(grid.y.size()) > kMaxCells)
    throw InputError("trace", "at most 1e6 grid cells",
                     std::to_string(grid.x.size()) + " x " + std::to_string(grid.y.size()));
  grid.cells.resize(grid.x.size() * grid.y.size());
  for (std::size_t iy = 0; iy < grid.y.size(); ++iy)
    for (std::size_t ix = 0; ix < grid.x.size(); ++ix)
      grid.cells[grid.cell_index(ix, iy)].ix = ix, grid.cells[grid.cell_index(ix, iy)].iy = iy;
  for (std::size_t row = 0; row < trace.row_count(); ++row) {
    if (!std::isfinite(xs[row]) || !std::isfinite(ys[row])) continue;
    MapCell& cell =
        grid.cells[grid.cell_index(position(grid.x, xs[row]), position(grid.y, ys[row]))];
    cell.rows.push_back(row);
    const bool better = !cell.representative || (!std::isfinite(values[*cell.representative]) &&
                                                 std::isfinite(values[row]));
    if (better) cell.representative = row;
  }
  return grid;
}

std::string map_viewer(const MapInput& input, const MapGrid& grid, const MapOptions& options) {
  validate(options.run);
  const Trace& trace = *input.trace;
  const std::size_t ix = *trace.find(input.x), iy = *trace.find(input.y);
  const std::size_t ic = *trace.find(input.color);
  const Shown sx = shown(trace, ix), sy = shown(trace, iy), sc = shown(trace, ic);
  std::vector<double> value(grid.cells.size(), NAN);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t c = 0; c < grid.cells.size(); ++c) {
    if (!grid.cells[c].representative) continue;
    value[c] = trace.column(ic)[*grid.cells[c].representative] * sc.scale;
    if (std::isfinite(value[c])) lo = std::min(lo, value[c]), hi = std::max(hi, value[c]);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  auto [runs, run_index] = runs_json(input, options, grid);
  const std::string map =
      "{\"title\":" + detail::json_string(input.title) +
      ",\"xname\":" + detail::json_string(input.x) + ",\"yname\":" + detail::json_string(input.y) +
      ",\"xlabel\":" + detail::json_string(sx.label) +
      ",\"ylabel\":" + detail::json_string(sy.label) +
      ",\"colorlabel\":" + detail::json_string(sc.label) +
      ",\"width\":" + std::to_string(options.width) +
      ",\"height\":" + std::to_string(options.height) +
      ",\"x\":" + detail::json_significant(scaled(grid.x, sx.scale), 9) +
      ",\"y\":" + detail::json_significant(scaled(grid.y, sy.scale), 9) +
      ",\"value\":" + detail::json_significant(value, 6) +
      ",\"range\":" + detail::json_significant({lo, hi}, 6) +
      ",\"columns\":" + names_json(trace.names()) + ",\"units\":" + names_json(trace.units()) +
      ",\"rows\":" + rows_json(trace, grid) + ",\"run_index\":" + detail::json_fixed(run_index, 0) +
      "}";
  return detail::viewer_page(input.title,
                             "{\"kind\":\"map\",\"map\":" + map + ",\"runs\":" + runs + "}");
}

void check_map_extension(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool html = (lower.size() > 5 && lower.compare(lower.size() - 5, 5, ".html") == 0) ||
                    (lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".htm") == 0);
  if (!html) throw InputError("out", "a file name ending in .html", "\"" + path + "\"");
}

void write_map_viewer(const MapInput& input, const MapOptions& options, const std::string& path) {
  check_map_extension(path);
  check_output_path(path);
  if (!input.trace) throw InputError("trace", "a trace", "none");
  if (options.width < 300 || options.width > 4000)
    throw InputError("width", "a whole number of pixels in [300, 4000]",
                     std::to_string(options.width));
  if (options.height < 200 || options.height > 4000)
    throw InputError("height", "a whole number of pixels in [200, 4000]",
                     std::to_string(options.height));
  const MapGrid grid = map_grid(*input.trace, input.x, input.y, input.color);
  const std::string text = map_viewer(input, grid, options);
  write_files_atomically({{path, [&](std::FILE* file) {
                             if (std::fwrite(text.data(), 1, text.size(), file) != text.size())
                               throw std::runtime_error("cannot write " + path + ": " +
                                                        std::strerror(errno));
                           }}});
}

}  // namespace hoplab
