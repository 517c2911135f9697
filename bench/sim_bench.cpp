// Speed of the simulated leg: real-time factor (simulated seconds per wall-clock second) of ODE
// at dt = 1e-4 with the SLIPic controller, from the Fig. 2 apex (0.5 m, 2.5 m/s), 3 hops, with
// the default trace (a row every 1 ms) and with every step recorded.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/sim/leg_sim.hpp"

namespace {
using namespace hoplab;

void legsim_hops(benchmark::State& state, double trace_dt) {
  LegSimParams params;
  params.trace_dt = trace_dt;
  LegSim sim(params);
  FlatTerrain ground(0);
  double simulated = 0;
  long ode_steps = 0;
  for (auto _ : state) {
    LegSimResult r = sim.run({0, 0.5, 2.5}, 0.3, 3, ground);
    if (!r.ok) state.SkipWithError(r.detail.c_str());
    simulated += r.ode_steps * params.dt;
    ode_steps += r.ode_steps;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["ode_steps/s"] = benchmark::Counter(ode_steps, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(legsim_hops, trace_1ms, 1e-3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(legsim_hops, trace_every_step, 0.0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
