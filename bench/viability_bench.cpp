// Speed of viability studies: the 180 x 161 state-action map of the 80 kg SLIP (vibly's SLIP
// demo; scripts/viability.lua) through the cell engine on 1 and 2 workers (the speedup is the
// ratio of the two), the same map as the time hop.viability takes (map and analysis), and the
// analysis alone (landings, kernel, measures, robustness) of that map.
#include <benchmark/benchmark.h>

#include <cmath>

#include "hoplab/analysis/viability.hpp"
#include "hoplab/analysis/viability_study.hpp"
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

}  // namespace

BENCHMARK_MAIN();
