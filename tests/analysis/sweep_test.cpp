// Sweeps (analysis/sweep.hpp) through the cell engine against independent per-cell analysis
// calls, worker-count independence, interruption and bad input.
#include "hoplab/analysis/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;
const FlatTerrain ground(0);

SweepSpec small_spec(const StepModel& model) {
  SweepSpec spec;
  spec.variants = {{&model, 0.0}};
  spec.alpha = {11 * deg, 13 * deg};
  spec.k = {4000, 6000};
  spec.E = {25, 35};  // 25 J cannot reach y_max: its cells scan a shorter range
  spec.y_min = 0.25;
  spec.y_max = 0.6;
  spec.n_heights = 71;
  return spec;
}

StudyResult run(const SweepSpec& spec, int workers = 0,
                const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  EngineOptions options;
  options.workers = workers;
  options.progress = progress;
  return run_study(sweep_study(spec, ground), options);
}

Trace trace_of(const SweepSpec& spec, int workers = 0) {
  const Study study = sweep_study(spec, ground);
  EngineOptions options;
  options.workers = workers;
  return sweep_trace(spec, study, run_study(study, options));
}

std::string message_of(const SweepSpec& spec) {
  try {
    sweep_study(spec, ground);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// The value columns of a sweep cell's rows: y, vx, slope, stable, basin_lower, basin_upper,
// basin_measure, n_fixed.
constexpr std::size_t kWidth = 8;

// Equal as numbers, or both NaN.
bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

TEST(Sweep, CellsEqualIndependentFixedPointAndBasinCalls) {
  HybridModel model = slipic_model();
  SweepSpec spec = small_spec(model);
  StudyResult result = run(spec);
  ASSERT_EQ(result.end, StudyEnd::complete);
  ASSERT_EQ(result.cells.size(), 8u);
  int stable_cells = 0;
  std::size_t cell = 0;
  for (double alpha : spec.alpha)
    for (double k : spec.k)
      for (double E : spec.E) {
        SCOPED_TRACE("alpha " + std::to_string(alpha / deg) + " k " + std::to_string(k) + " E " +
                     std::to_string(E));
        const CellResult& c = result.cells[cell++];
        ASSERT_EQ(c.status, CellStatus::done);
        HybridModel fresh = slipic_model();
        const std::unique_ptr<StepData> fresh_data = fresh.make_data();
        StepCommand command;
        command.alpha = alpha;
        command.k = k;
        // The scan as documented: the grid's heights up to E / (m g).
        const double spacing = (spec.y_max - spec.y_min) / (spec.n_heights - 1);
        int n = spec.n_heights;
        while (spec.y_min + spacing * (n - 1) > E / (fresh.mass() * fresh.gravity())) --n;
        const double y_max = n == spec.n_heights ? spec.y_max : spec.y_min + spacing * (n - 1);
        auto points = fixed_points(fresh, *fresh_data, command, E, spec.y_min, y_max, n, ground);
        auto basins = basin(fresh, *fresh_data, command, E, spec.y_min, y_max, n, ground);
        const std::vector<double>& v = c.rows.values;
        ASSERT_EQ(c.rows.row_count(kWidth), std::max<std::size_t>(1, points.size()));
        std::size_t b = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
          EXPECT_EQ(v[i * kWidth + 0], points[i].y);
          EXPECT_EQ(v[i * kWidth + 2], points[i].slope);
          EXPECT_EQ(v[i * kWidth + 3], points[i].stable ? 1.0 : 0.0);
          EXPECT_EQ(v[i * kWidth + 7], static_cast<double>(points.size()));
          if (!points[i].stable) continue;
          ASSERT_LT(b, basins.size());
          EXPECT_EQ(v[i * kWidth + 4], basins[b].lower);
          EXPECT_EQ(v[i * kWidth + 5], basins[b].upper);
          EXPECT_EQ(v[i * kWidth + 6], basins[b].measure);
          ++b;
        }
        EXPECT_EQ(b, basins.size());
        stable_cells += !basins.empty();
      }
  EXPECT_GT(stable_cells, 0);  // the comparison covered basins
}

TEST(Sweep, TraceHasARowPerFixedPointAndANanRowForEmptyCells) {
  HybridModel slip = slip_model();
  SweepSpec spec;
  spec.variants = {{&slip, 0.0}};
  spec.alpha = {21 * deg};
  spec.k = {5000, 8000};  // at 8000 N/m there is no fixed point (checked below)
  spec.E = {35};
  spec.y_min = 0.25;
  spec.y_max = 0.6;
  spec.n_heights = 71;
  const Study study = sweep_study(spec, ground);
  StudyResult result = run_study(study, {});
  Trace trace = sweep_trace(spec, study, result);
  EXPECT_EQ(trace.names(),
            (std::vector<std::string>{"alpha", "k", "E", "y", "vx", "slope", "stable",
                                      "basin_lower", "basin_upper", "basin_measure", "n_fixed"}));
  EXPECT_EQ(trace.units()[*trace.find("basin_lower")], "m");
  EXPECT_EQ(trace.units()[*trace.find("vx")], "m/s");
  std::size_t expected_rows = 0;
  for (const CellResult& cell : result.cells) expected_rows += cell.rows.row_count(kWidth);
  ASSERT_EQ(trace.row_count(), expected_rows);
  const auto& k = trace.column("k");
  const auto& y = trace.column("y");
  const auto& stable = trace.column("stable");
  const auto& lower = trace.column("basin_lower");
  // No fixed point at 8000 N/m: its one row is NaN with n_fixed = 0.
  ASSERT_EQ(result.cells[1].rows.row_count(kWidth), 1u);
  ASSERT_TRUE(std::isnan(result.cells[1].rows.values[0]));
  EXPECT_EQ(k.back(), 8000);
  EXPECT_TRUE(std::isnan(y.back()));
  EXPECT_EQ(trace.column("n_fixed").back(), 0);
  for (std::size_t r = 0; r < trace.row_count(); ++r)
    if (stable[r] == 0) {
      EXPECT_TRUE(std::isnan(lower[r])) << "row " << r;
    }
  EXPECT_EQ(trace.metadata()["complete"], true);
}

TEST(Sweep, ResultsAreIdenticalForAnyWorkerCount) {
  SlipicParams backward;
  backward.leg.knee = Knee::backward;
  HybridModel forward_model = slipic_model(), backward_model = slipic_model(backward);
  SweepSpec spec = small_spec(forward_model);
  spec.variants = {{&forward_model, 0.0}, {&backward_model, 1.0}};
  spec.variant_column = "knee";
  spec.alpha = {5 * deg, 11 * deg, 13 * deg};
  std::vector<Trace> traces;
  // One worker computes whole cells; more share each cell's stages (fixed points, then each
  // height's destination, then each basin edge).
  for (int workers : {1, 2, 3}) traces.push_back(trace_of(spec, workers));
  ASSERT_EQ(traces[0].names().front(), "knee");
  const std::vector<double>& lower = traces[0].column("basin_lower");
  EXPECT_GE(std::count_if(lower.begin(), lower.end(), [](double y) { return std::isfinite(y); }),
            4);
  for (std::size_t t = 1; t < traces.size(); ++t) {
    ASSERT_EQ(traces[t].row_count(), traces[0].row_count());
    for (std::size_t c = 0; c < traces[0].column_count(); ++c)
      for (std::size_t r = 0; r < traces[0].row_count(); ++r)
        ASSERT_TRUE(same(traces[t].column(c)[r], traces[0].column(c)[r]))
            << traces[0].names()[c] << " row " << r << " workers " << t + 1;
  }
}

TEST(Sweep, AnInterruptStopsItAndKeepsTheCellsDone) {
  HybridModel model = slipic_model();
  SweepSpec spec = small_spec(model);
  spec.alpha.clear();
  for (int a = 0; a < 200; ++a) spec.alpha.push_back((5 + 0.05 * a) * deg);
  clear_interrupt();
  // At the first progress report (after 0.1 s), as the SIGINT handler would.
  const Study study = sweep_study(spec, ground);
  EngineOptions options;
  options.workers = 2;
  options.progress = [](std::size_t, std::size_t) { request_interrupt(); };
  StudyResult result = run_study(study, options);
  clear_interrupt();
  EXPECT_EQ(result.end, StudyEnd::interrupted);
  EXPECT_GT(result.cells_done, 0u);
  EXPECT_LT(result.cells_done, result.cells.size());
  std::size_t done = 0;
  for (const CellResult& cell : result.cells) done += cell.status == CellStatus::done;
  EXPECT_EQ(done, result.cells_done);
  Trace trace = sweep_trace(spec, study, result);
  EXPECT_EQ(trace.metadata()["complete"], false);
  EXPECT_EQ(trace.metadata()["cells_done"], result.cells_done);

  // Pending before the start: no cell runs.
  request_interrupt();
  StudyResult none = run_study(study, {});
  clear_interrupt();
  EXPECT_EQ(none.end, StudyEnd::interrupted);
  EXPECT_EQ(none.cells_done, 0u);
}

// 10000 x 10000 cells ended in std::bad_alloc: the count is capped with a message naming it.
TEST(Sweep, TooManyCellsIsAnInputError) {
  HybridModel model = slip_model();
  SweepSpec spec = small_spec(model);
  spec.alpha.assign(10000, 10 * deg);
  spec.k.assign(10000, 4000);
  EXPECT_EQ(message_of(spec),
            "alpha x k x E must be at most 1000000 cells, got 200000000 (1 models x 10000 x 10000 "
            "x 2)");
}

TEST(Sweep, BadInputNamesTheParameter) {
  HybridModel model = slip_model();
  SweepSpec spec = small_spec(model);
  SweepSpec bad = spec;
  bad.alpha.clear();
  EXPECT_EQ(message_of(bad), "alpha must be a non-empty list, got an empty one");
  bad = spec;
  bad.alpha[1] = M_PI / 2;
  EXPECT_NE(message_of(bad).find("alpha[2] must be in (-pi/2, pi/2)"), std::string::npos);
  bad = spec;
  bad.k[0] = -5;
  EXPECT_EQ(message_of(bad), "k[1] must be > 0, got -5");
  bad = spec;
  bad.E[0] = NAN;
  EXPECT_NE(message_of(bad).find("E[1] must be"), std::string::npos);
  bad = spec;
  bad.y_max = bad.y_min;
  EXPECT_NE(message_of(bad).find("y must be an ascending range"), std::string::npos);
  EngineOptions options;
  options.workers = -1;
  try {
    run_study(sweep_study(spec, ground), options);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "workers must be >= 1 (0: every core), got -1");
  }
}

}  // namespace
}  // namespace hoplab
