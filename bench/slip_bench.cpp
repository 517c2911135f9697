// Speed of the SLIP engine: apex-to-apex steps per second (odeint and CVODE stance paths) and a
// 100 x 100 (alpha, k) stability map with 200 apex heights a cell on 1 and 2 workers.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/analysis/sweep.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace {
using namespace hoplab;
constexpr double deg = M_PI / 180;

// Fig. 2 apex (0.5 m, 2.5 m/s) at its periodic alpha, so each step starts from a realistic apex.
void apex_to_apex(benchmark::State& state, StanceIntegratorKind integrator) {
  SlipParams params;
  params.stance.integrator = integrator;
  HybridModel model = slip_model(params);
  FlatTerrain ground(0);
  StepCommand command;
  command.alpha = 24.3 * deg;
  for (auto _ : state) {
    StepResult r = model.step({0, 0.5, 2.5}, command, ground);
    benchmark::DoNotOptimize(r.apex.y);
  }
  state.counters["steps/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(apex_to_apex, odeint, StanceIntegratorKind::odeint);
BENCHMARK_CAPTURE(apex_to_apex, cvode, StanceIntegratorKind::cvode);

// Robot scale, E = 35 J (Fig. 3a): alpha 15-30 deg, k 2000-10000 N/m, apex 0.26-0.66 m, through
// the cell engine on 1 and 2 workers (state.range(0)); the speedup is the ratio of the two.
void stability_map_100x100(benchmark::State& state) {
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
  const Study study = sweep_study(spec, ground);
  EngineOptions options;
  options.workers = static_cast<int>(state.range(0));
  std::size_t points = 0;
  for (auto _ : state) {
    const StudyResult result = run_study(study, options);
    points = 0;  // rows with a fixed point (y is the first value column)
    const std::size_t width = study.value_columns.size();
    for (const CellResult& cell : result.cells)
      for (std::size_t r = 0; r < cell.rows.row_count(width); ++r)
        points += !std::isnan(cell.rows.values[r * width]);
  }
  state.counters["fixed_points"] = static_cast<double>(points);
  state.counters["workers"] = static_cast<double>(options.workers);
}
BENCHMARK(stability_map_100x100)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
