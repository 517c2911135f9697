#include "sweep_cell.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "basin_search.hpp"
#include "sweep_stages.hpp"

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
std::vector<FixedPoint> cell_fixed_points(const StepModel& model, StepData& data,
                                          const StepCommand& command, double E,
                                          const HeightScan& scan, const Terrain& terrain) {
  if (scan.n < 2) return {};
  return fixed_points(model, data, command, E, scan.y_min, scan.y_max, scan.n, terrain);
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

StepData& SweepWorker::data(std::size_t variant) {
  std::unique_ptr<StepData>& data = data_[variant];
  if (!data) data = spec_->variants[variant].model->make_data();
  return *data;
}

CellRows SweepWorker::compute(std::size_t index) {
  const SweepSpec& spec = *spec_;
  const CellIndex c = cell_index(spec, index);
  const StepModel& m = *spec.variants[c.variant].model;
  StepData& d = data(c.variant);
  const StepCommand command = cell_command(spec, c);
  const double E = spec.E[c.E];
  const HeightScan scan = cell_scan(spec, m, E);
  const std::vector<FixedPoint> points = cell_fixed_points(m, d, command, E, scan, terrain_);
  std::vector<BasinInterval> basins;
  if (spec.basins && !points.empty())
    basins = basin(m, d, command, E, points, scan.y_min, scan.y_max, scan.n, terrain_,
                   spec.max_iterations, spec.basin_tolerance);
  return cell_rows(spec, points, basins);
}

StagePayload SweepWorker::compute_task(const CellTask& task) {
  const SweepSpec& spec = *spec_;
  const CellIndex c = cell_index(spec, task.cell);
  const StepModel& m = *spec.variants[c.variant].model;
  StepData& d = data(c.variant);
  const StepCommand command = cell_command(spec, c);
  const double E = spec.E[c.E];
  switch (static_cast<SweepStage>(task.stage)) {
    case SweepStage::fixed_points: {
      const HeightScan scan = cell_scan(spec, m, E);
      return encode(ScannedCell{scan, cell_fixed_points(m, d, command, E, scan, terrain_)});
    }
    case SweepStage::destinations: {
      const HeightTask height = decode_height_task(task.input);
      const Attractors a = basin_search::attractors(height.cell.points, m.touchdown_length());
      const double y = height.cell.scan.height(height.height);
      return encode_label(
          basin_search::destination(m, d, command, E, terrain_, a, y, spec.max_iterations));
    }
    case SweepStage::edges: {
      const EdgeTask edge = decode_edge_task(task.input);
      const Attractors a = basin_search::attractors(edge.cell.points, m.touchdown_length());
      return encode_edge(basin_search::bisect_edge(m, d, command, E, terrain_, a, edge.edge,
                                                   spec.max_iterations, spec.basin_tolerance));
    }
  }
  throw std::logic_error("a sweep cell has no stage " + std::to_string(task.stage));
}

namespace {

CellPlan next_stage(SweepStage stage, std::vector<StagePayload> tasks) {
  CellPlan plan;
  plan.stage = static_cast<std::uint32_t>(stage);
  plan.tasks = std::move(tasks);
  return plan;
}

CellPlan rows_plan(CellRows rows) {
  CellPlan plan;
  plan.rows = std::move(rows);
  return plan;
}

}  // namespace

// After the fixed points: a task per scanned height; after the destinations: a task per basin
// edge; after the edges (or with no edge): the rows.
CellPlan advance_sweep_cell(const SweepSpec& spec, std::size_t cell,
                            const std::vector<StageOutputs>& stages) {
  const ScannedCell scanned = decode_scanned(stages.at(0).parts.at(0));
  const StepModel& model = *spec.variants[cell_index(spec, cell).variant].model;
  const Attractors a = basin_search::attractors(scanned.points, model.touchdown_length());
  const auto done = static_cast<SweepStage>(stages.back().stage);
  if (!spec.basins || a.stable.empty()) return rows_plan(cell_rows(spec, scanned.points, {}));
  if (done == SweepStage::fixed_points) {
    std::vector<StagePayload> tasks;
    for (int i = 0; i < scanned.scan.n; ++i) tasks.push_back(encode(HeightTask{scanned, i}));
    return next_stage(SweepStage::destinations, std::move(tasks));
  }
  std::vector<int> labels;
  for (const StagePayload& label : stages.at(1).parts) labels.push_back(decode_label(label));
  const std::vector<BasinBrackets> brackets = basin_search::brackets(a, scanned.scan, labels);
  const std::vector<EdgeBracket> edges = basin_search::edge_list(brackets);
  if (done == SweepStage::destinations && !edges.empty()) {
    std::vector<StagePayload> tasks;
    for (const EdgeBracket& edge : edges) tasks.push_back(encode(EdgeTask{scanned, edge}));
    return next_stage(SweepStage::edges, std::move(tasks));
  }
  std::vector<double> bisected;
  if (done == SweepStage::edges)
    for (const StagePayload& edge : stages.back().parts) bisected.push_back(decode_edge(edge));
  return rows_plan(cell_rows(spec, scanned.points,
                             basin_search::intervals(a, scanned.scan, labels, brackets, bisected)));
}

}  // namespace hoplab::sweep_cell
