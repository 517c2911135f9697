// Speed of the simulated leg: real-time factor (simulated seconds per wall-clock second) of ODE
// at dt = 1e-4 with the SLIPic controller, from the Fig. 2 apex (0.5 m, 2.5 m/s), 3 hops, with
// the default trace (a row every 1 ms) and with every step recorded, and over step terrain.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/plan/polyline_terrain.hpp"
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

// The same over the Fig. 4 steps: the foot against the exact profile in closed form.
void legsim_hops_on_steps(benchmark::State& state) {
  LegSim sim(LegSimParams{});
  const PolylineTerrain steps = step_terrain(
      {{0, 0}, {1.25, -0.08}, {2.65, 0.08}, {3.65, 0.02}, {4.85, 0.05}, {6.35, -0.08}});
  double simulated = 0;
  for (auto _ : state) {
    LegSimResult r = sim.run({0, 0.5, 2.5}, 0.3, 2, steps);
    if (!r.ok) state.SkipWithError(r.detail.c_str());
    simulated += r.ode_steps * 1e-4;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(legsim_hops_on_steps)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
