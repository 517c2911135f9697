// Cost of one leg-fit evaluation (fit/leg_readouts.hpp): every target of the paper for the
// paper leg, and each figure's computation alone, so the fit's run time (evaluations x this)
// can be predicted and the slowest read-out found.
#include <benchmark/benchmark.h>

#include "hoplab/fit/leg_readouts.hpp"
#include "hoplab/fit/leg_targets.hpp"
#include "hoplab/leg/presets.hpp"

namespace {
using namespace hoplab;

void readouts(benchmark::State& state, std::vector<std::string> names) {
  const LegParams leg = leg_preset("paper");
  if (names.empty())
    for (const LegTarget& t : paper_targets()) names.push_back(t.name);
  for (auto _ : state) benchmark::DoNotOptimize(leg_readouts(leg, names));
  state.counters["legs/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(readouts, every_target, std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readouts, fig2, std::vector<std::string>{"fig2_alpha"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readouts, fig3c, std::vector<std::string>{"fig3c_speed_35"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readouts, fig4, std::vector<std::string>{"fig4_energy_step"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readouts, fig5a, std::vector<std::string>{"fig5_peak_torque"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readouts, fig5b, std::vector<std::string>{"fig5b_stiffness"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
