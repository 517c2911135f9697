// Writing the viewer of the 7-hop Fig. 4 run (issue 17 target: under a second, under 2 MB): the
// ODE leg over the Fig. 4 terrain planned with SLIPic, +11.5 J at the fourth stance (as in
// scripts/fig4_deadbeat.lua), run once; then hop.animate writes it, timed, as the user calls it
// (the Lua binding, the scene, the page and the atomic write). The SVG and GIF for comparison.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "hoplab/lua/runtime.hpp"

namespace {
using namespace hoplab;

constexpr const char* kFig4Run = R"(
  terrain = hop.terrain.steps{
    {x = 0, h = 0}, {x = 1.25, h = -0.08}, {x = 2.65, h = 0.08}, {x = 3.65, h = 0.02},
    {x = 4.85, h = 0.05}, {x = 6.35, h = -0.08}}
  local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
  local sim = hop.legsim{leg = leg, terrain = terrain}
  run = sim:run{y = 0.5, vx = 2.5, steps = 7, planner = hop.deadbeat{model = hop.slipic{leg = leg}},
                commands = {{hop = 1, y = 0.5, vx = 2.5}, {hop = 4, dE = 11.5}}}
  assert(run.ok, run.reason)
)";

lua::Runtime& fig4_runtime() {
  static lua::Runtime runtime(
      {std::filesystem::temp_directory_path() / ("hoplab-view-bench-" + std::to_string(getpid())),
       "view_bench",
       {}});
  static const bool ran = runtime.run_chunk(kFig4Run, "=fig4") == lua::RunStatus::ok;
  if (!ran) throw std::runtime_error("the Fig. 4 run failed");
  return runtime;
}

void write_viewer(benchmark::State& state, const std::string& file) {
  lua::Runtime& runtime = fig4_runtime();
  const std::string chunk = "hop.animate{run = run, terrain = terrain, out = '" + file + "'}";
  for (auto _ : state)
    if (runtime.run_chunk(chunk, "=animate") != lua::RunStatus::ok)
      state.SkipWithError("hop.animate failed");
  const auto path = runtime.context().out_dir / file;
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
  std::filesystem::remove(runtime.context().out_dir);  // empty now; made again when needed
}
BENCHMARK_CAPTURE(write_viewer, html, "fig4_run.html")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_viewer, svg, "fig4_run.svg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_viewer, gif, "fig4_run.gif")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
