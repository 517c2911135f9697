// Speed of the simulated leg: real-time factor (simulated seconds per wall-clock second) of ODE
// at dt = 1e-4 with the SLIPic controller and the ground's contact in every phase, from the
// Fig. 2 apex (0.5 m, 2.5 m/s), 3 hops, with the default trace (a row every 1 ms) and with every
// step recorded, and over step terrain; the cost of one step of the leg's return maps; and the
// run's time per ODE step against the ODE world's alone (legsim_against_engine).
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/presets.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/sim/leg_world.hpp"
#include "hoplab/sim/legsim_step_model.hpp"
#include "hoplab/sim/terrain_contact.hpp"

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
  const std::unique_ptr<StepData> data = model.make_data();
  StepCommand command;
  command.alpha = 12 * M_PI / 180;
  const FlatTerrain ground(0);
  const Apex start{0, 0.3072, 2.633}, nudged{0, 0.3073, 2.633};
  Apex apex = start;
  for (auto _ : state) {
    const StepResult s = model.step(*data, apex, command, ground);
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

// The thread's CPU time, so that other processes on the machine take nothing from either part.
struct CpuClock {
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<CpuClock>;
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(duration(t.tv_sec * 1000000000LL + t.tv_nsec));
  }
};

// The run against its engine: the same 3 hops from the Fig. 2 apex (trace every 1 ms), and the
// ODE world alone replaying them. The replay starts the world as the run starts it (the
// touchdown posture, every body at 2.5 m/s) and steps it with the run's torques of every step
// (recorded once with a row per step), on each of the run's stance rows with the ground's
// contact at the foot's nearest ground point (sim/terrain_contact.hpp): all of LegWorld::step's
// work (dWorldStep and the friction passes) and a contact query per stance step, none of the
// controllers, observations, checks or trace. The run repeats a part step at each touchdown to
// meet the ground, so the replay follows it closely, not exactly; both have the same contact
// steps (the counters). Both are timed in CPU time in each iteration, one after the other;
// legsim_over_engine is the run's CPU time per ODE step over the replay's (1 = no overhead).
void legsim_against_engine(benchmark::State& state) {
  const LegSimParams params;
  const FlatTerrain ground(0);
  const Apex start{0, 0.5, 2.5};
  const double alpha = 0.3;
  LegSimParams every_step = params;
  every_step.trace_dt = 0;
  const LegSimResult recorded = LegSim(every_step).run(start, alpha, 3, ground);
  if (!recorded.ok) return state.SkipWithError(recorded.detail.c_str());
  const std::vector<double>& tau_hip = recorded.trace.column("tau_hip");
  const std::vector<double>& tau_knee = recorded.trace.column("tau_knee");
  const std::vector<double>& phase = recorded.trace.column("phase");
  const std::size_t steps = tau_hip.size() - 1;  // the last row is the final apex

  LegSim sim(params);
  LegWorld world(params.leg, params.g);
  const TerrainContact contact(ground, params.foot_radius);
  const Posture posture = posture_at_cog(params.leg, alpha, params.l0, Vec2(start.x, start.y));
  Vec4 qd0;
  qd0 << start.vx, 0, 0, 0;
  std::vector<GroundContact> touching;
  using Clock = CpuClock;
  Clock::duration in_run{}, in_engine{};
  long run_steps = 0, stance_rows = 0, contact_steps = 0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const LegSimResult r = sim.run(start, alpha, 3, ground);
    const Clock::time_point t1 = Clock::now();
    world.set_state(posture.q, qd0);
    for (std::size_t i = 0; i < steps; ++i) {
      touching.clear();
      if (phase[i] != 0) {  // the run's stance: the foot on the ground, however close it is
        const FootContact c = contact.nearest(world.foot_position(), 1e-2);
        touching.push_back({c.normal, -c.clearance, params.mu});
      }
      contact_steps += !touching.empty();
      world.step(params.dt, Vec2(tau_hip[i], tau_knee[i]), touching);
    }
    const Clock::time_point t2 = Clock::now();
    if (!r.ok) return state.SkipWithError(r.detail.c_str());
    in_run += t1 - t0;
    in_engine += t2 - t1;
    run_steps += r.ode_steps;
    for (std::size_t i = 0; i < steps; ++i) stance_rows += phase[i] != 0;
  }
  const double run_ns = std::chrono::duration<double, std::nano>(in_run).count() / run_steps;
  const double engine_ns = std::chrono::duration<double, std::nano>(in_engine).count() /
                           (static_cast<double>(steps) * static_cast<double>(state.iterations()));
  state.counters["legsim_ns_per_step"] = run_ns;
  state.counters["engine_ns_per_step"] = engine_ns;
  state.counters["legsim_over_engine"] = run_ns / engine_ns;
  state.counters["run_stance_steps"] = static_cast<double>(stance_rows) / state.iterations();
  state.counters["replay_contact_steps"] = static_cast<double>(contact_steps) / state.iterations();
}
BENCHMARK(legsim_against_engine)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
