#include "sweep_cell.hpp"

#include <algorithm>
#include <cmath>

#include "basin_search.hpp"

namespace hoplab::sweep_cell {
namespace {

using basin_search::Attractors;
using basin_search::BasinBrackets;
using basin_search::EdgeBracket;
using basin_search::HeightScan;

// The heights a cell scans: the spec's, cut where the energy cannot reach (same spacing). A
// scan of fewer than 2 heights has no fixed point.
HeightScan cell_scan(const SweepSpec& spec, const StepModel& model, double E) {
  const double spacing = (spec.y_max - spec.y_min) / (spec.n_heights - 1);
  const double y_top = E / (model.mass() * model.gravity());
  HeightScan scan{spec.y_min, spec.y_max, spec.n_heights};
  if (y_top < spec.y_max) {
    int n = static_cast<int>(std::floor((y_top - spec.y_min) / spacing)) + 1;
    while (n >= 2 && spec.y_min + spacing * (n - 1) > y_top) --n;
    scan.n = n;
    scan.y_max = spec.y_min + spacing * (n - 1);
  }
  return scan;
}

// The cell's fixed points over its scan (none when the scan has fewer than 2 heights).
std::vector<FixedPoint> cell_fixed_points(StepModel& model, const StepCommand& command, double E,
                                          const HeightScan& scan, const Terrain& terrain) {
  if (scan.n < 2) return {};
  return fixed_points(model, command, E, scan.y_min, scan.y_max, scan.n, terrain);
}

StepCommand cell_command(const SweepSpec& spec, const CellIndex& c) {
  StepCommand command;
  command.alpha = spec.alpha[c.alpha];
  command.k = spec.k[c.k];
  return command;
}

// One row per fixed point: y, vx, slope, stable, [basin_lower, basin_upper, basin_measure,]
// n_fixed; a cell without any: one row of NaN with n_fixed = 0.
CellRows cell_rows(const SweepSpec& spec, const std::vector<FixedPoint>& points,
                   const std::vector<BasinInterval>& basins) {
  CellRows rows;
  const double count = static_cast<double>(points.size());
  if (points.empty()) {
    rows.values.assign(spec.basins ? 7 : 4, NAN);
    rows.values.push_back(0.0);
  }
  for (const FixedPoint& p : points) {
    rows.values.insert(rows.values.end(), {p.y, p.vx, p.slope, p.stable ? 1.0 : 0.0});
    if (spec.basins) {
      auto basin = std::find_if(basins.begin(), basins.end(),
                                [&](const BasinInterval& b) { return b.fixed_point.y == p.y; });
      const bool has = basin != basins.end();
      rows.values.insert(rows.values.end(), {has ? basin->lower : NAN, has ? basin->upper : NAN,
                                             has ? basin->measure : NAN});
    }
    rows.values.push_back(count);
  }
  return rows;
}

// Stage 0's output, which later stages' inputs begin with: the scan, the number of fixed
// points, then each fixed point.
constexpr std::size_t kScanValues = 4, kPointValues = 4;

std::vector<double> encode(const HeightScan& scan, const std::vector<FixedPoint>& points) {
  std::vector<double> values{scan.y_min, scan.y_max, static_cast<double>(scan.n),
                             static_cast<double>(points.size())};
  for (const FixedPoint& p : points)
    values.insert(values.end(), {p.y, p.vx, p.slope, p.stable ? 1.0 : 0.0});
  return values;
}

struct CellScan {
  HeightScan scan;
  std::vector<FixedPoint> points;
  std::vector<double> extra;  // what a task's input adds after them
};

CellScan decode(const std::vector<double>& values) {
  CellScan out;
  out.scan = HeightScan{values[0], values[1], static_cast<int>(values[2])};
  const auto points = static_cast<std::size_t>(values[3]);
  for (std::size_t i = 0; i < points; ++i) {
    const double* p = values.data() + kScanValues + kPointValues * i;
    out.points.push_back(FixedPoint{p[0], p[1], p[2], p[3] != 0.0});
  }
  out.extra.assign(
      values.begin() + static_cast<std::ptrdiff_t>(kScanValues + kPointValues * points),
      values.end());
  return out;
}

}  // namespace

CellIndex cell_index(const SweepSpec& spec, std::size_t cell) {
  CellIndex c;
  c.E = cell % spec.E.size();
  cell /= spec.E.size();
  c.k = cell % spec.k.size();
  cell /= spec.k.size();
  c.alpha = cell % spec.alpha.size();
  c.variant = cell / spec.alpha.size();
  return c;
}

StepModel& SweepWorker::model(std::size_t variant) {
  std::unique_ptr<StepModel>& model = models_[variant];
  if (!model) model = spec_->variants[variant].model->clone();
  return *model;
}

CellRows SweepWorker::compute(std::size_t index) {
  const SweepSpec& spec = *spec_;
  const CellIndex c = cell_index(spec, index);
  StepModel& m = model(c.variant);
  const StepCommand command = cell_command(spec, c);
  const double E = spec.E[c.E];
  const HeightScan scan = cell_scan(spec, m, E);
  const std::vector<FixedPoint> points = cell_fixed_points(m, command, E, scan, terrain_);
  std::vector<BasinInterval> basins;
  if (spec.basins && !points.empty())
    basins = basin(m, command, E, points, scan.y_min, scan.y_max, scan.n, terrain_,
                   spec.max_iterations, spec.basin_tolerance);
  return cell_rows(spec, points, basins);
}

CellRows SweepWorker::compute_task(const CellTask& task) {
  const SweepSpec& spec = *spec_;
  const CellIndex c = cell_index(spec, task.cell);
  StepModel& m = model(c.variant);
  const StepCommand command = cell_command(spec, c);
  const double E = spec.E[c.E];
  CellRows out;
  if (task.stage == 0) {
    const HeightScan scan = cell_scan(spec, m, E);
    out.values = encode(scan, cell_fixed_points(m, command, E, scan, terrain_));
    return out;
  }
  // Stages 1 and 2: the input is stage 0's output and then a height's index (1) or an edge (2).
  const CellScan cell = decode(task.input);
  const Attractors a = basin_search::attractors(cell.points, m.touchdown_length());
  if (task.stage == 1) {
    const double y = cell.scan.height(static_cast<int>(cell.extra[0]));
    out.values = {
        double(basin_search::destination(m, command, E, terrain_, a, y, spec.max_iterations))};
    return out;
  }
  const EdgeBracket bracket{static_cast<int>(cell.extra[0]), cell.extra[1], cell.extra[2]};
  out.values = {basin_search::bisect_edge(m, command, E, terrain_, a, bracket, spec.max_iterations,
                                          spec.basin_tolerance)};
  return out;
}

CellPlan advance_sweep_cell(const SweepSpec& spec, std::size_t cell,
                            const std::vector<std::vector<CellRows>>& outputs) {
  const std::vector<double>& stage0 = outputs[0][0].values;
  const CellScan scanned = decode(stage0);
  const StepModel& model = *spec.variants[cell_index(spec, cell).variant].model;
  const Attractors a = basin_search::attractors(scanned.points, model.touchdown_length());
  CellPlan plan;
  if (!spec.basins || a.stable.empty()) {
    plan.rows = cell_rows(spec, scanned.points, {});
    return plan;
  }
  if (outputs.size() == 1) {  // stage 1: every scanned height
    for (int i = 0; i < scanned.scan.n; ++i) {
      plan.tasks.push_back(stage0);
      plan.tasks.back().push_back(i);
    }
    return plan;
  }
  std::vector<int> labels;
  for (const CellRows& label : outputs[1]) labels.push_back(static_cast<int>(label.values.at(0)));
  const std::vector<BasinBrackets> brackets = basin_search::brackets(a, scanned.scan, labels);
  const std::vector<EdgeBracket> edges = basin_search::edge_list(brackets);
  if (outputs.size() == 2 && !edges.empty()) {  // stage 2: every edge
    for (const EdgeBracket& edge : edges) {
      plan.tasks.push_back(stage0);
      plan.tasks.back().insert(plan.tasks.back().end(),
                               {double(edge.fixed_point), edge.inside, edge.outside});
    }
    return plan;
  }
  std::vector<double> bisected;
  if (outputs.size() == 3)
    for (const CellRows& edge : outputs[2]) bisected.push_back(edge.values.at(0));
  plan.rows = cell_rows(spec, scanned.points,
                        basin_search::intervals(a, scanned.scan, labels, brackets, bisected));
  return plan;
}

}  // namespace hoplab::sweep_cell
