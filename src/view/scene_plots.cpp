// The plots linked to an animation: the energy split against time, and over stance the knee
// torque against its deflection (articulated leg, paper Fig. 5) or the leg force against the
// leg length (point mass). Columns in rad are shown in deg.
#include <algorithm>
#include <cmath>
#include <string>

#include "scene_detail.hpp"

namespace hoplab::detail {
namespace {

struct StancePlot {
  const char* x;
  const char* y;
  const char* title;
};
constexpr StancePlot kStancePlots[] = {
    {"knee_deflection", "tau_knee", "knee torque against deflection (stance)"},
    {"l", "F_leg", "leg force against length (stance)"},
};

// A column in display units.
struct DisplayColumn {
  const std::vector<double>* values = nullptr;
  double scale = 1.0;
  std::string label;
  double at(std::size_t row) const { return (*values)[row] * scale; }
};

DisplayColumn display_column(const Trace& trace, std::size_t index) {
  DisplayColumn column{&trace.column(index), 1.0, trace.names()[index]};
  std::string unit = trace.units()[index];
  if (unit == "rad") {
    column.scale = 180.0 / M_PI;
    unit = "deg";
  }
  if (!unit.empty()) column.label += " (" + unit + ")";
  return column;
}

// Rows at an even stride to at most about max_points, with both sides of each phase change.
std::vector<std::size_t> plot_rows(const std::vector<double>& phase, std::size_t max_points) {
  const std::size_t n = phase.size();
  const std::size_t stride =
      max_points > 0 ? std::max<std::size_t>(1, (n + max_points - 1) / max_points) : 1;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < n; ++i) {
    const bool change =
        (i > 0 && phase[i] != phase[i - 1]) || (i + 1 < n && phase[i] != phase[i + 1]);
    if (i % stride == 0 || i + 1 == n || change) rows.push_back(i);
  }
  return rows;
}

std::optional<ScenePlot> energy_plot(const Trace& trace, const std::vector<std::size_t>& rows) {
  ScenePlot plot;
  plot.title = "energy split";
  plot.x_label = "t (s)";
  plot.y_label = "energy (J)";
  const std::vector<double>& t = trace.column("t");
  for (std::size_t row : rows) plot.x.push_back(t[row]);
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    if (trace.names()[c].rfind("E_", 0) != 0) continue;
    DisplayColumn column = display_column(trace, c);
    ScenePlot::Curve curve{trace.names()[c], {}};
    for (std::size_t row : rows) curve.y.push_back(column.at(row));
    plot.curves.push_back(std::move(curve));
  }
  if (plot.curves.empty()) return std::nullopt;
  return plot;
}

ScenePlot stance_plot(const Trace& trace, const StancePlot& spec,
                      const std::vector<std::size_t>& rows, const std::vector<SceneFrame>& frames) {
  const DisplayColumn x = display_column(trace, *trace.find(spec.x));
  const DisplayColumn y = display_column(trace, *trace.find(spec.y));
  const std::vector<double>& phase = trace.column("phase");
  ScenePlot plot;
  plot.title = spec.title;
  plot.x_label = x.label;
  plot.y_label = y.label;
  plot.against_time = false;
  // One curve per stance, so each hop's loop has its own colour ("hop 1", "hop 2", ...).
  std::size_t stances = 0;
  bool in_stance = false;
  for (std::size_t row : rows) {
    const bool stance = phase[row] >= 0.5;
    if (stance && !in_stance) ++stances;
    in_stance = stance;
  }
  // Past kMaxLoops the colours repeat, so a long run's page stays small.
  constexpr std::size_t kMaxLoops = 12;
  const std::size_t loops = std::clamp<std::size_t>(stances, 1, kMaxLoops);
  for (std::size_t k = 1; k <= loops; ++k)
    plot.curves.push_back({"hop " + std::to_string(k) + (stances > kMaxLoops ? "+12n" : ""), {}});
  std::size_t stance_index = 0;
  in_stance = false;
  for (std::size_t row : rows) {
    const bool stance = phase[row] >= 0.5;
    if (stance && !in_stance) ++stance_index;
    in_stance = stance;
    plot.x.push_back(stance ? x.at(row) : NAN);
    for (std::size_t k = 0; k < loops; ++k)
      plot.curves[k].y.push_back(stance && (stance_index + loops - 1) % loops == k ? y.at(row)
                                                                                   : NAN);
  }
  for (const SceneFrame& f : frames) {
    plot.cursor_x.push_back(f.stance ? x.at(f.row) : NAN);
    plot.cursor_y.push_back(f.stance ? y.at(f.row) : NAN);
  }
  return plot;
}

}  // namespace

std::vector<ScenePlot> linked_plots(const Trace& trace, const std::vector<SceneFrame>& frames,
                                    std::size_t max_points) {
  const std::vector<std::size_t> rows = plot_rows(trace.column("phase"), max_points);
  std::vector<ScenePlot> plots;
  if (auto energy = energy_plot(trace, rows)) plots.push_back(std::move(*energy));
  for (const StancePlot& spec : kStancePlots)
    if (trace.find(spec.x) && trace.find(spec.y))
      plots.push_back(stance_plot(trace, spec, rows, frames));
  return plots;
}

}  // namespace hoplab::detail
