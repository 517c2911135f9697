// Sweeps (plan/sweep.hpp) against independent per-cell analysis calls, thread-count
// independence, interruption and bad input.
#include "hoplab/analysis/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

std::string message_of(const SweepSpec& spec) {
  try {
    sweep(spec, ground);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// Equal as numbers, or both NaN.
bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

TEST(Sweep, CellsEqualIndependentFixedPointAndBasinCalls) {
  HybridModel model = slipic_model();
  SweepSpec spec = small_spec(model);
  SweepResult result = sweep(spec, ground);
  ASSERT_TRUE(result.complete);
  ASSERT_EQ(result.cells.size(), 8u);
  int stable_cells = 0;
  for (const SweepCell& cell : result.cells) {
    SCOPED_TRACE("alpha " + std::to_string(spec.alpha[cell.alpha] / deg) + " k " +
                 std::to_string(spec.k[cell.k]) + " E " + std::to_string(spec.E[cell.E]));
    ASSERT_TRUE(cell.done);
    HybridModel fresh = slipic_model();
    StepCommand command;
    command.alpha = spec.alpha[cell.alpha];
    command.k = spec.k[cell.k];
    const double E = spec.E[cell.E];
    // The scan as documented: the grid's heights up to E / (m g).
    const double spacing = (spec.y_max - spec.y_min) / (spec.n_heights - 1);
    int n = spec.n_heights;
    while (spec.y_min + spacing * (n - 1) > E / (fresh.mass() * fresh.gravity())) --n;
    const double y_max = n == spec.n_heights ? spec.y_max : spec.y_min + spacing * (n - 1);
    auto points = fixed_points(fresh, command, E, spec.y_min, y_max, n, ground);
    auto basins = basin(fresh, command, E, spec.y_min, y_max, n, ground);
    ASSERT_EQ(cell.fixed_points.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(cell.fixed_points[i].y, points[i].y);
      EXPECT_EQ(cell.fixed_points[i].slope, points[i].slope);
      EXPECT_EQ(cell.fixed_points[i].stable, points[i].stable);
    }
    ASSERT_EQ(cell.basins.size(), basins.size());
    for (std::size_t i = 0; i < basins.size(); ++i) {
      EXPECT_EQ(cell.basins[i].lower, basins[i].lower);
      EXPECT_EQ(cell.basins[i].upper, basins[i].upper);
      EXPECT_EQ(cell.basins[i].measure, basins[i].measure);
    }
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
  SweepResult result = sweep(spec, ground);
  Trace trace = sweep_trace(spec, result);
  EXPECT_EQ(trace.names(),
            (std::vector<std::string>{"alpha", "k", "E", "y", "vx", "slope", "stable",
                                      "basin_lower", "basin_upper", "basin_measure", "n_fixed"}));
  EXPECT_EQ(trace.units()[*trace.find("basin_lower")], "m");
  EXPECT_EQ(trace.units()[*trace.find("vx")], "m/s");
  std::size_t expected_rows = 0;
  for (const SweepCell& cell : result.cells)
    expected_rows += std::max<std::size_t>(1, cell.fixed_points.size());
  ASSERT_EQ(trace.row_count(), expected_rows);
  const auto& k = trace.column("k");
  const auto& y = trace.column("y");
  const auto& stable = trace.column("stable");
  const auto& lower = trace.column("basin_lower");
  ASSERT_TRUE(result.cells[1].fixed_points.empty());
  EXPECT_EQ(k.back(), 8000);
  EXPECT_TRUE(std::isnan(y.back()));
  EXPECT_EQ(trace.column("n_fixed").back(), 0);
  for (std::size_t r = 0; r < trace.row_count(); ++r)
    if (stable[r] == 0) {
      EXPECT_TRUE(std::isnan(lower[r])) << "row " << r;
    }
  EXPECT_EQ(trace.metadata()["complete"], true);
}

TEST(Sweep, ResultsAreIdenticalForAnyThreadCount) {
  SlipicParams backward;
  backward.leg.knee = Knee::backward;
  HybridModel forward_model = slipic_model(), backward_model = slipic_model(backward);
  SweepSpec spec = small_spec(forward_model);
  spec.variants = {{&forward_model, 0.0}, {&backward_model, 1.0}};
  spec.variant_column = "knee";
  spec.alpha = {5 * deg, 11 * deg, 13 * deg};
  std::vector<Trace> traces;
  for (int threads : {1, 2, 3}) {
    spec.threads = threads;
    traces.push_back(sweep_trace(spec, sweep(spec, ground)));
  }
  ASSERT_EQ(traces[0].names().front(), "knee");
  for (std::size_t t = 1; t < traces.size(); ++t) {
    ASSERT_EQ(traces[t].row_count(), traces[0].row_count());
    for (std::size_t c = 0; c < traces[0].column_count(); ++c)
      for (std::size_t r = 0; r < traces[0].row_count(); ++r)
        ASSERT_TRUE(same(traces[t].column(c)[r], traces[0].column(c)[r]))
            << traces[0].names()[c] << " row " << r << " threads " << t + 1;
  }
}

TEST(Sweep, AnInterruptStopsItAndKeepsTheCellsDone) {
  HybridModel model = slipic_model();
  SweepSpec spec = small_spec(model);
  spec.alpha.clear();
  for (int a = 0; a < 200; ++a) spec.alpha.push_back((5 + 0.05 * a) * deg);
  spec.threads = 2;
  clear_interrupt();
  // At the first progress report (after 0.1 s), as the SIGINT handler would.
  SweepResult result = sweep(spec, ground, [](std::size_t, std::size_t) { request_interrupt(); });
  clear_interrupt();
  EXPECT_FALSE(result.complete);
  EXPECT_GT(result.cells_done, 0u);
  EXPECT_LT(result.cells_done, result.cells.size());
  std::size_t done = 0;
  for (const SweepCell& cell : result.cells) done += cell.done;
  EXPECT_EQ(done, result.cells_done);
  Trace trace = sweep_trace(spec, result);
  EXPECT_EQ(trace.metadata()["complete"], false);
  EXPECT_EQ(trace.metadata()["cells_done"], result.cells_done);

  // Pending before the start: it stops while building the cell list, before any cell runs.
  request_interrupt();
  EXPECT_THROW(sweep(spec, ground), Interrupted);
  clear_interrupt();
}

// 2000 x 2000 cells took 18 s to list before Ctrl-C was seen, and 10000 x 10000 ended in
// std::bad_alloc: the count is capped with a message naming it, and Ctrl-C is polled while the
// list is built.
TEST(Sweep, TooManyCellsIsAnInputErrorAndBuildingTheListPollsCtrlC) {
  HybridModel model = slip_model();
  SweepSpec spec = small_spec(model);
  spec.alpha.assign(10000, 10 * deg);
  spec.k.assign(10000, 4000);
  EXPECT_EQ(message_of(spec),
            "alpha x k x E must be at most 1000000 cells, got 200000000 (1 models x 10000 x 10000 "
            "x 2)");
  spec.alpha.assign(1000, 10 * deg);
  spec.k.assign(1000, 4000);
  spec.E = {30};  // 1e6 cells: allowed
  clear_interrupt();
  request_interrupt();
  EXPECT_THROW(sweep(spec, ground), Interrupted);
  clear_interrupt();
}

TEST(Sweep, BadInputNamesTheParameter) {
  HybridModel model = slip_model();
  SweepSpec spec = small_spec(model);
  SweepSpec bad = spec;
  bad.alpha.clear();
  EXPECT_EQ(message_of(bad), "alpha must be a non-empty list, got an empty one");
  bad = spec;
  bad.alpha[1] = M_PI / 2;
  EXPECT_NE(message_of(bad).find("alpha[2] must be in (-pi/2, pi/2) rad"), std::string::npos);
  bad = spec;
  bad.k[0] = -5;
  EXPECT_EQ(message_of(bad), "k[1] must be a finite number > 0 (N/m), got -5");
  bad = spec;
  bad.E[0] = NAN;
  EXPECT_NE(message_of(bad).find("E[1] must be"), std::string::npos);
  bad = spec;
  bad.y_max = bad.y_min;
  EXPECT_NE(message_of(bad).find("y must be an ascending range"), std::string::npos);
  bad = spec;
  bad.threads = -1;
  EXPECT_EQ(message_of(bad), "threads must be >= 0, got -1");
}

}  // namespace
}  // namespace hoplab
