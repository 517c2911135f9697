// Speed of dead-beat planning (issue 6 target: one plan at most 1 ms): the alpha that holds the
// Fig. 4 apex (0.5 m, 2.5 m/s) over its uneven terrain, for SLIP and for SLIPic.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace {
using namespace hoplab;

void plan_one_hop(benchmark::State& state, const HybridModel& model, bool foothold_aware) {
  PlannerOptions options;
  if (foothold_aware) {
    options.foothold_margin = 0.03;
    options.y_tolerance = 0.003;
    options.vx_tolerance = 0.2;
  }
  options.alpha_min = 0.5 * M_PI / 180;
  options.alpha_max = 45 * M_PI / 180;
  DeadbeatPlanner planner(std::make_shared<HybridModel>(model), options);
  PolylineTerrain terrain = step_terrain(
      {{0, 0}, {1.25, -0.08}, {2.65, 0.08}, {3.65, 0.02}, {4.85, 0.05}, {6.35, -0.08}});
  const Apex apex{1.3, 0.5, 2.5};  // the second hop: touchdown on the lowered ground
  for (auto _ : state) {
    Plan plan = planner.plan(apex, {0.5, 0.0}, terrain);
    benchmark::DoNotOptimize(plan.command.alpha);
  }
  state.counters["plans/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(plan_one_hop, slip, slip_model(), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan_one_hop, slipic, slipic_model(), false)->Unit(benchmark::kMicrosecond);
// Footholds 3 cm from every step edge (the exact plan of this hop is clear of them).
BENCHMARK_CAPTURE(plan_one_hop, slipic_foothold_aware, slipic_model(), true)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
