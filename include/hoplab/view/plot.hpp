#pragma once
// Plots of Traces rendered by gnuplot (Debian gnuplot-nox) to PNG or SVG: lines of columns
// against t or each other, scatter plots colored by a column (a heat map of a sweep grid), and
// bands between two columns (basins of attraction). Axes are labelled with the columns' units;
// angles (unit rad) are shown in degrees unless asked otherwise.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/core/trace.hpp"

namespace hoplab {

// An image draws each row as a rectangle on the grid of the distinct x and y values (a
// state-action map, a sweep): filled by `color` where it is finite, else one colour per value
// of `group` (named by group_names), with the cells where `outline` is nonzero outlined.
enum class PlotKind { lines, points, linespoints, band, image };
// "lines", "points", "linespoints", "band", "image"; InputError("kind", ...) otherwise.
PlotKind plot_kind_from_name(const std::string& name);

// One thing drawn from one trace. Rows where a value is NaN, where the `where` column is 0 or
// NaN, or that `keep` leaves out, are not drawn (and break a line or band there).
struct PlotSeries {
  const Trace* trace = nullptr;
  std::string x;
  std::vector<std::string> y;  // one curve per column; a band needs exactly {lower, upper}
  PlotKind kind = PlotKind::lines;
  std::string label;  // legend text; default: the y column (with group: prefix of each entry)
  bool legend = true;
  std::string group;  // column: one curve per distinct value, "label group = value unit"
  std::map<double, std::string> group_names;  // legend name of a group value ({0: "forward"})
  std::string color;       // column: points and lines colored by its value (palette and color bar)
  std::string where;       // column: keep rows where it is nonzero (e.g. "stable")
  std::string outline;     // column (image): outline the cells where it is nonzero
  std::vector<char> keep;  // per row, nonzero to draw it (empty: every row)
  // The curves' colour ("#rrggbb" or a name of plot_color_names()) and dash ("solid",
  // "dashed", "dotted", "dashdot"); empty: the palette's next colour and solid lines.
  std::string line_color, dash;
};

// The 12 colours curves take in turn, then again with the next dash style.
const std::vector<std::string>& plot_palette();
// Colour names line_color accepts besides "#rrggbb".
const std::vector<std::string>& plot_color_names();

struct PlotSpec {
  std::vector<PlotSeries> series;
  std::string title;
  std::string xlabel, ylabel;  // default: the columns' names with their units
  std::optional<std::array<double, 2>> xrange, yrange;
  // Legend: "below" (the default: rows under the plot, which keeps its width), "outside" (right
  // of the plot; below with a colour bar), "top right", "top left", "bottom right",
  // "bottom left" (inside, boxed) or "off".
  std::string key = "below";
  bool degrees = true;            // columns in rad are drawn in deg
  int width = 900, height = 600;  // pixels
};

// The gnuplot script that draws `spec` into `output` (its terminal from the extension, .png or
// .svg). InputError(...) for unknown columns, a band without two columns, an empty
// spec, or no finite point at all.
std::string gnuplot_script(const PlotSpec& spec, const std::string& output);

// Renders to `path` (.png or .svg) through a gnuplot subprocess. The image is written under a
// temporary name in the same folder and renamed, so a failure leaves no file behind.
// std::runtime_error when gnuplot is missing or fails (with its message).
void render_plot(const PlotSpec& spec, const std::string& path);

}  // namespace hoplab
