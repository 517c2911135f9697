// Planning time per hop of the receding-horizon planner (issue 25 target: below 5 ms per hop
// for horizon 2 on one core): a SLIPic hop of the 0.25 m-segment leg at 2.2 m/s over random
// steps (width 0.5 m, max_height 0.06 m), foothold-aware (margin 0.03 m, y_tolerance 3 mm,
// vx_tolerance 0.2 m/s), for horizon 1, 2 and 3. Each iteration plans every hop of the 8-hop
// runs of four seeds, replaying the apexes of a horizon-3 run (so every horizon plans from the
// same apexes); items_per_second counts hops planned (1 / it: the time per hop).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace {
using namespace hoplab;

SlipicParams short_leg() {
  SlipicParams params;
  params.leg.thigh = {1.2, 0.25, 0.075, 0.004};
  params.leg.shank = {0.6, 0.25, 0.10, 0.002};
  return params;
}

PlannerOptions aware(int horizon) {
  PlannerOptions options;
  options.alpha_min = 0.5 * M_PI / 180;
  options.alpha_max = 45 * M_PI / 180;
  options.foothold_margin = 0.03;
  options.y_tolerance = 0.003;
  options.vx_tolerance = 0.2;
  options.horizon = horizon;
  return options;
}

struct Hop {
  std::uint64_t seed;
  Apex apex;
};

// The start apexes of the hops of horizon-3 runs from x = -0.25 m.
std::vector<Hop> hops_to_plan() {
  std::vector<Hop> out;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PolylineTerrain terrain = random_step_terrain(seed, 10, 0.5, 0.06);
    HybridModel planning = slipic_model(short_leg()), runner = slipic_model(short_leg());
    DeadbeatPlanner planner(std::make_shared<HybridModel>(planning), aware(3));
    const CommandSequence commands({{1, 0.5, 2.2, {}}});
    const TrajectoryResult run = run_trajectory(
        runner, *runner.make_data(), {-0.25, 0.5, 2.2},
        planned_command_law(planner, commands, terrain, nullptr, 8), 8, terrain, 1e-2);
    out.push_back({seed, {-0.25, 0.5, 2.2}});
    for (std::size_t i = 0; i + 1 < run.steps.size(); ++i) out.push_back({seed, run.steps[i].apex});
  }
  return out;
}

void plan_per_hop(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  static const std::vector<Hop> hops = hops_to_plan();
  std::vector<PolylineTerrain> terrains;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    terrains.push_back(random_step_terrain(seed, 10, 0.5, 0.06));
  HybridModel model = slipic_model(short_leg());
  DeadbeatPlanner planner(std::make_shared<HybridModel>(model), aware(horizon));
  const CommandSequence commands({{1, 0.5, 2.2, {}}});
  const double m = model.mass(), g = model.gravity();
  for (auto _ : state) {
    for (const Hop& hop : hops) {
      const PolylineTerrain& terrain = terrains[hop.seed - 1];
      auto next = [&](int, const Apex& a) -> std::optional<HopTarget> {
        return commands.target(1, m * g * a.y + 0.5 * m * a.vx * a.vx, m, g);
      };
      try {
        const Plan plan = planner.plan(hop.apex, next(0, hop.apex).value(), terrain, {}, next);
        benchmark::DoNotOptimize(plan.command.alpha);
      } catch (const InputError&) {  // a hop without a plan is timed as well
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(hops.size()));
}
BENCHMARK(plan_per_hop)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
