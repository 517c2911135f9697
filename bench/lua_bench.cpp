// The cost of the Lua binding: one SLIP apex-to-apex step called as s:step{...} from Lua against
// the same step called in C++, in one run, so their ratio (the binding's overhead: reading the
// options, checking them, building the result table) is measured on the same machine state.
// A Lua loop runs the calls, so the interpreter's per-call dispatch is part of the Lua figure.
#include <benchmark/benchmark.h>

#include "step_setup.hpp"

namespace {
using namespace hoplab;
using bench::kAlpha;
using bench::kCallsPerIteration;
using bench::step_in_cpp;
using bench::step_runtime;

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

BENCHMARK(step_in_cpp);

}  // namespace

BENCHMARK_MAIN();
