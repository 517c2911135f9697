#pragma once
// The setup the binding benchmarks share (lua_bench.cpp, python_bench.cpp): a Lua runtime with a
// SLIP model `s` and `steps(n)`, a Lua loop of n calls s:step{y = 0.5, vx = 2.5, alpha = kAlpha}
// returning the last apex height; and the same step in C++.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "hoplab/lua/runtime.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace hoplab::bench {

constexpr int kCallsPerIteration = 100;
constexpr double kAlpha = 24.3 * M_PI / 180;  // the Fig. 2 apex's periodic alpha

inline lua::Runtime& step_runtime() {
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

// The same step called in C++.
inline void step_in_cpp(benchmark::State& state) {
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
}  // namespace hoplab::bench
