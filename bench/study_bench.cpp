// Speed of the cell engine (engine/cell_engine.hpp) on 1 and 2 workers, in one run so the
// parallel speedup is the ratio of two rows measured under the same load:
// - a SLIP 100 x 100 (alpha, k) stability map at E = 35 J, 200 apex heights a cell (Fig. 3a's
//   robot scale: alpha 15-30 deg, k 2000-10000 N/m, apex 0.26-0.66 m);
// - the ODE-leg sweep of issue 11 (alpha 16-21 deg in 6 cells, E = 35 J, apex 0.27-0.6 m in
//   20 heights) with basins; its edges are bisected to 1 mm (basin_tolerance) and each apex
//   gets 100 iterations to return, where the issue's own call (1e-9 m, 1000) takes 775 s of
//   CPU.
// Under MPI (mpirun -n 2 build/bench/study_bench --benchmark_filter=/1) every rank runs the same
// benchmarks and the cells are spread over the ranks: /1 is then one worker per rank. Only
// rank 0 prints.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <cmath>

#include "hoplab/analysis/sweep.hpp"
#include "hoplab/engine/mpi.hpp"
#include "hoplab/sim/legsim_step_model.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace {
using namespace hoplab;
constexpr double deg = M_PI / 180;

// Runs `study` once per iteration on state.range(0) workers (per MPI rank) and counts the rows
// with a fixed point (y, the first value column, not NaN).
void run(benchmark::State& state, const Study& study) {
  EngineOptions options;
  options.workers = static_cast<int>(state.range(0));
  std::size_t points = 0;
  for (auto _ : state) {
    const StudyResult result = run_study(study, options);
    if (result.end != StudyEnd::complete) state.SkipWithError(result.message.c_str());
    points = 0;
    const std::size_t width = study.value_columns.size();
    for (const CellResult& cell : result.cells)
      for (std::size_t r = 0; r < cell.rows.row_count(width); ++r)
        points += !std::isnan(cell.rows.values[r * width]);
  }
  state.counters["fixed_points"] = static_cast<double>(points);
  state.counters["workers"] = static_cast<double>(options.workers);
  state.counters["ranks"] = static_cast<double>(mpi::size());
}

void slip_stability_map_100x100(benchmark::State& state) {
  HybridModel model = slip_model();
  StabilityMapSpec map;
  map.alpha_min = 15 * deg;
  map.alpha_max = 30 * deg;
  map.n_alpha = 100;
  map.k_min = 2000;
  map.k_max = 10000;
  map.n_k = 100;
  map.E = 35;
  map.y_min = 0.26;
  map.y_max = 0.66;
  map.n_heights = 200;
  const FlatTerrain ground(0);
  const SweepSpec spec = stability_map_sweep(model, map);
  run(state, sweep_study(spec, ground));
}
BENCHMARK(slip_stability_map_100x100)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

void legsim_sweep_6_cells(benchmark::State& state) {
  LegSimStepModel leg{LegSimParams{}};
  SweepSpec spec;
  spec.variants = {{&leg, 0.0}};
  for (int a = 16; a <= 21; ++a) spec.alpha.push_back(a * deg);
  spec.k = {leg.stiffness()};
  spec.E = {35};
  spec.y_min = 0.27;
  spec.y_max = 0.6;
  spec.n_heights = 20;
  spec.max_iterations = 100;
  spec.basin_tolerance = 1e-3;
  const FlatTerrain ground(0);
  run(state, sweep_study(spec, ground));
}
BENCHMARK(legsim_sweep_6_cells)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  hoplab::mpi::Session mpi(&argc, &argv);
  if (hoplab::mpi::rank() != 0) {  // one report: the other ranks' output goes nowhere
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, STDOUT_FILENO);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  mpi.end(0);
  return 0;
}
