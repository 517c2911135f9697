// Speed of the SLIP engine: apex-to-apex steps per second (odeint and CVODE stance paths) and a
// 100 x 100 (alpha, k) stability map with 200 apex heights a cell on every core.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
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

// Robot scale, E = 35 J (Fig. 3a): alpha 15-30 deg, k 2000-10000 N/m, apex 0.26-0.66 m.
void stability_map_100x100(benchmark::State& state) {
  HybridModel model = slip_model();
  StabilityMapSpec spec;
  spec.alpha_min = 15 * deg;
  spec.alpha_max = 30 * deg;
  spec.n_alpha = 100;
  spec.k_min = 2000;
  spec.k_max = 10000;
  spec.n_k = 100;
  spec.E = 35;
  spec.y_min = 0.26;
  spec.y_max = 0.66;
  spec.n_heights = 200;
  spec.threads = static_cast<int>(state.range(0));
  std::size_t points = 0;
  for (auto _ : state) {
    StabilityMap map = stability_map(model, spec, FlatTerrain(0));
    points = 0;
    for (const auto& cell : map.cells) points += cell.size();
  }
  state.counters["fixed_points"] = static_cast<double>(points);
}
BENCHMARK(stability_map_100x100)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
