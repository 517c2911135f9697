// hop.sweep: fixed points and basins over lists of alpha, k and E (plan/sweep.hpp) as a Trace.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hoplab/analysis/sweep.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/lua/model_binding.hpp"
#include "hoplab/lua/terrain_arg.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "hoplab/view/progress_bar.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kFunction = "hop.sweep";

// A number or a list of numbers; `fallback` when nil and given.
std::vector<double> read_axis(Options& options, const char* key,
                              std::optional<double> fallback = std::nullopt) {
  lua_State* L = options.state();
  int type = options.push(key);
  std::vector<double> values;
  if (type == LUA_TNIL && fallback) {
    values.push_back(*fallback);
  } else if (type == LUA_TNUMBER) {
    values.push_back(check_number(L, -1, key));
  } else if (type == LUA_TTABLE) {
    lua_Integer count = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= count; ++i) {
      lua_geti(L, -1, i);
      std::string parameter = std::string(key) + "[" + std::to_string(i) + "]";
      values.push_back(check_number(L, -1, parameter.c_str()));
      lua_pop(L, 1);
    }
    if (values.empty()) throw InputError(key, "a non-empty list", "an empty one");
  } else {
    throw InputError(key, "a number or a list of numbers (hop.range(a, b, n))",
                     describe_value(L, -1));
  }
  lua_pop(L, 1);
  return values;
}

// y = hop.range(y_min, y_max, n): ascending, evenly spaced heights.
void read_heights(Options& options, SweepSpec& spec) {
  std::vector<double> y = read_axis(options, "y");
  const std::string shown = "{" + format_number(y.front()) + ", ..., " + format_number(y.back()) +
                            "} (" + std::to_string(y.size()) + " values)";
  if (y.size() < 2 || !(y.back() > y.front()))
    throw InputError("y", "at least 2 ascending heights (hop.range(y_min, y_max, n))", shown);
  const double spacing = (y.back() - y.front()) / static_cast<double>(y.size() - 1);
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::abs(y[i] - (y.front() + spacing * static_cast<double>(i))) > 1e-9 * spacing)
      throw InputError("y", "evenly spaced ascending heights (hop.range(y_min, y_max, n))", shown);
  spec.y_min = y.front();
  spec.y_max = y.back();
  spec.n_heights = static_cast<int>(y.size());
}

int read_whole(Options& options, const char* key, int fallback, int lowest, const char* rule) {
  double value = options.number(key, fallback);
  if (value != std::floor(value) || value < lowest || value > 1e6)
    throw InputError(key, rule, format_number(value));
  return static_cast<int>(value);
}

// knee = {"forward", "backward"}: one SLIPic per knee direction, labelled 0 and 1.
std::vector<std::unique_ptr<StepModel>> read_knees(Options& options, const StepModel& model) {
  lua_State* L = options.state();
  std::vector<std::unique_ptr<StepModel>> models;
  int type = options.push("knee");
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return models;
  }
  const SlipicParams* slipic = slipic_params(model);
  if (!slipic)
    throw InputError("knee", "used with a SLIPic model (hop.slipic)",
                     "a " + model.name() + " model");
  if (type == LUA_TSTRING) {
    lua_createtable(L, 1, 0);
    lua_insert(L, -2);
    lua_rawseti(L, -2, 1);
  } else if (type != LUA_TTABLE) {
    throw InputError("knee", "a list of \"forward\" and \"backward\"", describe_value(L, -1));
  }
  lua_Integer count = luaL_len(L, -1);
  if (count == 0) throw InputError("knee", "a non-empty list", "an empty one");
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_geti(L, -1, i);
    std::string name = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
    if (name != "forward" && name != "backward")
      throw InputError("knee[" + std::to_string(i) + "]", "\"forward\" or \"backward\"",
                       describe_value(L, -1));
    lua_pop(L, 1);
    SlipicParams params = *slipic;
    params.leg.knee = knee_from_name(name);
    models.push_back(std::make_unique<HybridModel>(slipic_model(params)));
  }
  lua_pop(L, 1);
  return models;
}

ProgressBar::Mode read_progress(Options& options) {
  lua_State* L = options.state();
  int type = options.push("progress");
  ProgressBar::Mode mode = ProgressBar::Mode::automatic;
  if (type == LUA_TBOOLEAN)
    mode = lua_toboolean(L, -1) ? ProgressBar::Mode::always : ProgressBar::Mode::never;
  else if (type != LUA_TNIL)
    throw InputError("progress", "true or false", describe_value(L, -1));
  lua_pop(L, 1);
  // Batch mode (hoplab run, which sets an output folder) draws no bar unless asked.
  if (mode == ProgressBar::Mode::automatic && !run_context(L).out_dir.empty())
    mode = ProgressBar::Mode::never;
  return mode;
}

int sweep(lua_State* L) {
  Options options(L, 1);
  if (options.push("model") == LUA_TNIL) throw InputError("model", "a model", "nil");
  const StepModel& model = check_model(L, -1, "model");
  lua_pop(L, 1);
  SweepSpec spec;
  spec.alpha = read_axis(options, "alpha");
  spec.k = read_axis(options, "k", model.stiffness());
  spec.E = read_axis(options, "E");
  if (options.has("y")) {
    read_heights(options, spec);
  } else {
    // From the lowest touchdown height to the highest apex the largest energy allows.
    double widest = 0;
    for (double alpha : spec.alpha) widest = std::max(widest, std::abs(alpha));
    spec.y_min = model.touchdown_length() * std::cos(std::min(widest, M_PI / 2));
    spec.y_max = *std::max_element(spec.E.begin(), spec.E.end()) / (model.mass() * model.gravity());
    spec.n_heights = 200;
  }
  std::vector<std::unique_ptr<StepModel>> knees = read_knees(options, model);
  if (knees.empty()) {
    spec.variants.push_back({&model, 0.0});
  } else {
    spec.variant_column = "knee";
    for (const auto& knee_model : knees) {
      const Knee knee = slipic_params(*knee_model)->leg.knee;
      spec.variants.push_back({knee_model.get(), knee == Knee::forward ? 0.0 : 1.0});
    }
  }
  spec.threads = read_whole(options, "threads", 0, 0, "a whole number >= 0 (0: every core)");
  spec.max_iterations = read_whole(options, "max_iterations", 1000, 1, "a whole number >= 1");
  ProgressBar::Mode progress = read_progress(options);
  auto terrain = read_terrain_option(options);
  options.finish();

  SweepResult result;
  {
    ProgressBar bar(kFunction, progress);
    result = hoplab::sweep(
        spec, *terrain, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
  }
  Trace trace = sweep_trace(spec, result);
  if (!result.complete) {
    // Ctrl-C: the interrupt hook would raise "interrupted" at the next call (a finalizer run by
    // the allocations below, or the return) and lose the rows done. This raises it instead, as
    // the hook does (once, then removed), after keeping the rows where the user can get them.
    lua_sethook(L, nullptr, 0, 0);
    lua_getglobal(L, "hop");
    if (lua_istable(L, -1)) {
      push_trace(L, std::move(trace));
      lua_setfield(L, -2, "interrupted_sweep");
    }
    lua_pop(L, 1);
    throw std::runtime_error("hop.sweep: interrupted after " + std::to_string(result.cells_done) +
                             " of " + std::to_string(result.cells.size()) +
                             " cells; their rows are in hop.interrupted_sweep");
  }
  push_trace(L, std::move(trace));
  return 1;
}

}  // namespace

void open_sweep(lua_State* L, int hop) {
  set_function(
      L, hop, "sweep", protected_function<sweep>,
      {"hop.sweep{model=, alpha=, k=model's, E=, y=hop.range(l0 cos(alpha), E/(m g), 200), "
       "knee={\"forward\", \"backward\"}, threads=0, progress=, max_iterations=1000, terrain=0} "
       "-> trace",
       "fixed points and basins of every (knee, alpha, k, E) cell on every core; one row per "
       "fixed point: [knee,] alpha, k, E, y, vx, slope, stable, basin_lower, basin_upper, "
       "basin_measure, n_fixed"});
}

}  // namespace hoplab::lua
