// The cost of the Lua binding: one SLIP apex-to-apex step called as s:step{...} from Lua against
// the same step called in C++, in one run, so their ratio (the binding's overhead: reading the
// options, checking them, building the result table) is measured on the same machine state.
// A Lua loop runs the calls, so the interpreter's per-call dispatch is part of the Lua figure.
#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>

#include "hoplab/lua/runtime.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace {
using namespace hoplab;

constexpr int kCallsPerIteration = 100;
constexpr double kAlpha = 24.3 * M_PI / 180;  // the Fig. 2 apex's periodic alpha

lua::Runtime& step_runtime() {
  static lua::Runtime runtime({{}, "lua_bench", {}});
  static const bool ready = runtime.run_chunk(
                                "s = hop.slip{}\n"
                                "function steps(n)\n"
                                "  local r\n"
                                "  for i = 1, n do r = s:step{y = 0.5, vx = 2.5, alpha = " +
                                    std::to_string(kAlpha) +
                                    "} end\n"
                                    "  return r.y\n"
                                    "end",
                                "=lua_bench") == lua::RunStatus::ok;
  if (!ready) throw std::runtime_error("lua_bench: the setup chunk failed");
  return runtime;
}

void step_through_lua(benchmark::State& state) {
  lua::Runtime& runtime = step_runtime();
  lua_State* L = runtime.state();
  for (auto _ : state) {
    lua_getglobal(L, "steps");
    lua_pushinteger(L, kCallsPerIteration);
    if (runtime.call(1, 1) != LUA_OK) {
      state.SkipWithError("s:step failed");
      break;
    }
    benchmark::DoNotOptimize(lua_tonumber(L, -1));
    lua_pop(L, 1);
  }
  state.SetItemsProcessed(state.iterations() * kCallsPerIteration);
}
BENCHMARK(step_through_lua);

void step_in_cpp(benchmark::State& state) {
  HybridModel model = slip_model(SlipParams{});
  const std::unique_ptr<StepData> data = model.make_data();
  FlatTerrain ground(0);
  StepCommand command;
  command.alpha = std::stod(std::to_string(kAlpha));  // the alpha the Lua chunk reads
  for (auto _ : state) {
    for (int i = 0; i < kCallsPerIteration; ++i) {
      StepResult r = model.step(*data, {0, 0.5, 2.5}, command, ground);
      benchmark::DoNotOptimize(r.apex.y);
    }
  }
  state.SetItemsProcessed(state.iterations() * kCallsPerIteration);
}
BENCHMARK(step_in_cpp);

}  // namespace

BENCHMARK_MAIN();
