// Speed of the simulated leg: real-time factor (simulated seconds per wall-clock second) of ODE
// at dt = 1e-4 with the SLIPic controller and the ground's contact in every phase, from the
// Fig. 2 apex (0.5 m, 2.5 m/s), 3 hops, with the default trace (a row every 1 ms) and with every
// step recorded, and over step terrain; and the cost of one step of the leg's return maps.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/leg/presets.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/sim/legsim_step_model.hpp"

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

// One step of the return map at the paper leg's stable Fig. 3 gait (E = 35 J, alpha 12 deg):
// the reset map; the continuous map iterated (each step goes on from the last: one hop); the
// continuous map at a fresh apex (a lead-in hop first: two hops).
void legsim_map_step(benchmark::State& state, LegReturnMap map, bool iterated) {
  LegSimParams params;
  params.leg = leg_preset("paper");
  LegSimStepModel model(params, map);
  StepCommand command;
  command.alpha = 12 * M_PI / 180;
  const FlatTerrain ground(0);
  const Apex start{0, 0.3072, 2.633}, nudged{0, 0.3073, 2.633};
  Apex apex = start;
  for (auto _ : state) {
    const StepResult s = model.step(apex, command, ground);
    if (!s.ok) state.SkipWithError(s.detail.c_str());
    apex = iterated ? s.apex : (apex.y == start.y ? nudged : start);
  }
}
BENCHMARK_CAPTURE(legsim_map_step, reset, LegReturnMap::reset, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(legsim_map_step, continuous_iterated, LegReturnMap::continuous, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(legsim_map_step, continuous_fresh_apex, LegReturnMap::continuous, false)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
