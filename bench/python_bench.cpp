// The cost of the Python module: one SLIP apex-to-apex step called as s.step(...) from Python,
// against the same step through Lua (s:step{...}) and in C++ (step_setup.hpp, as lua_bench), in
// one run so the ratios are measured on the same machine state; and the apex map over a numpy
// array of 200 heights (one call, the loop in C++) from Python and from Lua.
//
// Python runs embedded (pybind11/embed.h: this binary is the interpreter) and imports the module
// from the build tree (build/python), exactly as a user's script would; the loops are Python
// loops, so the interpreter's per-call dispatch is part of the Python figure, as the Lua loop's is
// part of the Lua one. Google Benchmark times each batch of calls from C++.
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>

#include "step_setup.hpp"

namespace {
namespace py = pybind11;
using namespace hoplab;
using bench::kAlpha;
using bench::kCallsPerIteration;
using bench::step_in_cpp;
using bench::step_runtime;

constexpr int kHeights = 200;

// The interpreter with hoplab imported and the Python twins of step_setup.hpp's Lua functions.
py::module_& python() {
  static py::scoped_interpreter interpreter;
  static py::module_ main = [] {
    py::module_::import("sys").attr("path").attr("insert")(0, HOPLAB_PYTHON_DIR);
    py::module_ module = py::module_::import("__main__");
    py::exec(R"(
import numpy as np
import hoplab
s = hoplab.slip()
heights = np.linspace(0.3, 0.6, )" +
                 std::to_string(kHeights) + R"()
def steps(n, alpha):
    for _ in range(n):
        r = s.step(y=0.5, vx=2.5, alpha=alpha)
    return r.y
def apex_map(alpha):
    return len(s.apex_map(y=heights, alpha=alpha, E=43.4))
)",
             module.attr("__dict__"));
    return module;
  }();
  return main;
}

void step_through_python(benchmark::State& state) {
  py::object steps = python().attr("steps");
  for (auto _ : state) benchmark::DoNotOptimize(steps(kCallsPerIteration, kAlpha).cast<double>());
  state.SetItemsProcessed(state.iterations() * kCallsPerIteration);
}
BENCHMARK(step_through_python);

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

void apex_map_numpy_through_python(benchmark::State& state) {
  py::object apex_map = python().attr("apex_map");
  for (auto _ : state) benchmark::DoNotOptimize(apex_map(0.42).cast<int>());
  state.SetItemsProcessed(state.iterations() * kHeights);
}
BENCHMARK(apex_map_numpy_through_python)->Unit(benchmark::kMillisecond);

void apex_map_through_lua(benchmark::State& state) {
  lua::Runtime& runtime = step_runtime();
  lua_State* L = runtime.state();
  const std::string chunk = "return #s:apex_map{y = hop.range(0.3, 0.6, " +
                            std::to_string(kHeights) + "), alpha = 0.42, E = 43.4}";
  for (auto _ : state) {
    if (luaL_loadstring(L, chunk.c_str()) != LUA_OK || runtime.call(0, 1) != LUA_OK) {
      state.SkipWithError("s:apex_map failed");
      break;
    }
    benchmark::DoNotOptimize(lua_tointeger(L, -1));
    lua_pop(L, 1);
  }
  state.SetItemsProcessed(state.iterations() * kHeights);
}
BENCHMARK(apex_map_through_lua)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
