// Speed of viability studies: the 180 x 161 state-action map of the 80 kg SLIP (vibly's SLIP
// demo; scripts/viability.lua) through the cell engine on 1 and 2 workers (the speedup is the
// ratio of the two), the same map as the time hop.viability takes (map and analysis), the
// analysis alone (landings, kernel, measures, robustness) of that map, and the whole
// hop.viability call through Lua (map, analysis and its pairs and states traces) on 1 and 2
// workers.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hoplab/analysis/viability.hpp"
#include "hoplab/analysis/viability_study.hpp"
#include "hoplab/analysis/viability_trace.hpp"
#include "hoplab/lua/runtime.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace {
using namespace hoplab;
constexpr double deg = M_PI / 180;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

// m = 80 kg, k = 8200 N/m, l0 = 1 m at the energy of an apex of 0.85 m at 5.5 m/s; s from 0.1 to
// 1 (180 values, 1 excluded), alpha from -10 to 70 deg (161 values).
ViabilityProblem slip80(const StepModel& model) {
  ViabilityProblem p;
  p.model = &model;
  p.states.kind = StateKind::normalized_height;
  p.states.first = linspace(0.1, 1 - 0.9 / 180, 180);
  p.states.E = 80 * 9.81 * 0.85 + 0.5 * 80 * 5.5 * 5.5;
  p.actions.alpha = linspace(-10 * deg, 70 * deg, 161);
  return p;
}

HybridModel human() {
  SlipParams params;
  params.m = 80;
  params.spring.k = 8200;
  params.l0 = 1;
  params.g = 9.81;
  return slip_model(params);
}

void slip80_map(benchmark::State& state) {
  const HybridModel model = human();
  const ViabilityProblem problem = slip80(model);
  EngineOptions options;
  options.workers = static_cast<int>(state.range(0));
  std::size_t viable = 0;
  for (auto _ : state) {
    const StateActionMap map = compute_state_action_map(problem, options);
    viable = analyze_viability(map, {}).viable_pairs;
  }
  state.counters["viable_pairs"] = static_cast<double>(viable);
  state.counters["workers"] = static_cast<double>(options.workers);
}
BENCHMARK(slip80_map)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void slip80_analysis(benchmark::State& state) {
  const HybridModel model = human();
  const StateActionMap map = compute_state_action_map(slip80(model));
  for (auto _ : state) benchmark::DoNotOptimize(analyze_viability(map, {}).kernel.size);
}
BENCHMARK(slip80_analysis)->Unit(benchmark::kMillisecond);

// The pairs and states traces hop.viability returns, from the analysed map, their pair rows
// filled on 1 and 2 threads.
void slip80_traces(benchmark::State& state) {
  const HybridModel model = human();
  const StateActionMap map = compute_state_action_map(slip80(model));
  const ViabilityResult result = analyze_viability(map, {});
  const int workers = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(viability_pair_trace(map, result, workers).row_count());
    benchmark::DoNotOptimize(viability_state_trace(map, result).row_count());
  }
  state.counters["workers"] = workers;
}
BENCHMARK(slip80_traces)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// hop.viability itself, through Lua, on the same 180 x 161 map: the cell engine's map, the
// analysis and the two traces (pairs, states) it returns, on 1 and 2 workers in one run (the
// speedup of the whole study is the ratio of the two rows).
lua::Runtime& lua_runtime() {
  static lua::Runtime runtime({std::filesystem::temp_directory_path() /
                                   ("hoplab-viability-bench-" + std::to_string(getpid())),
                               "viability_bench",
                               {}});
  return runtime;
}

void hop_viability(benchmark::State& state) {
  lua::Runtime& runtime = lua_runtime();
  const std::string chunk =
      "local human = hop.slip{m = 80, k = 8200, l0 = 1, g = 9.81}\n"
      "local v = hop.viability{model = human, state = {s = hop.range(0.1, 1 - 0.9 / 180, 180)},\n"
      "  E = 80 * 9.81 * 0.85 + 0.5 * 80 * 5.5 ^ 2,\n"
      "  action = {alpha = hop.range(hop.deg(-10), hop.deg(70), 161)}, workers = " +
      std::to_string(state.range(0)) +
      "}\n"
      "assert(#v.pairs == 180 * 161)\n";
  for (auto _ : state)
    if (runtime.run_chunk(chunk, "=viability") != lua::RunStatus::ok)
      state.SkipWithError("hop.viability failed");
  state.counters["workers"] = static_cast<double>(state.range(0));
}
BENCHMARK(hop_viability)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
