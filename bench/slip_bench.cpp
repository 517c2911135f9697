// Speed of the SLIP engine: apex-to-apex steps per second (odeint and CVODE stance paths). The
// 100 x 100 stability map is in study_bench.cpp, with the other cell-engine benchmarks.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/slip/slip_model.hpp"

namespace {
using namespace hoplab;
constexpr double deg = M_PI / 180;

// Fig. 2 apex (0.5 m, 2.5 m/s) at its periodic alpha, so each step starts from a realistic apex.
void apex_to_apex(benchmark::State& state, StanceIntegratorKind integrator) {
  SlipParams params;
  params.stance.integrator = integrator;
  HybridModel model = slip_model(params);
  const std::unique_ptr<StepData> data = model.make_data();
  FlatTerrain ground(0);
  StepCommand command;
  command.alpha = 24.3 * deg;
  for (auto _ : state) {
    StepResult r = model.step(*data, {0, 0.5, 2.5}, command, ground);
    benchmark::DoNotOptimize(r.apex.y);
  }
  state.counters["steps/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(apex_to_apex, odeint, StanceIntegratorKind::odeint);
BENCHMARK_CAPTURE(apex_to_apex, cvode, StanceIntegratorKind::cvode);

}  // namespace

BENCHMARK_MAIN();
