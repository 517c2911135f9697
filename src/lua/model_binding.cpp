#include "hoplab/lua/model_binding.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <tuple>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/run_commands.hpp"
#include "hoplab/lua/terrain_arg.hpp"
#include "hoplab/lua/values.hpp"
#include "hoplab/model/trajectory.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kModelMarker = "__hoplab_model";

// The object at 1 and "<model>:<method>" for messages.
struct Self {
  StepModel& model;
  std::string function;
};

Self self(lua_State* L, const char* method) {
  StepModel& model = check_model(L, 1, "self");
  return {model, model.name() + ":" + method};
}

// terrain= of a model method, or the model's own ground (sim:model()'s simulation terrain).
std::shared_ptr<const Terrain> read_model_terrain(Options& options, const StepModel& model) {
  if (!options.has("terrain"))
    if (std::shared_ptr<const Terrain> own = model.default_terrain()) return own;
  return read_terrain_option(options);
}

StepCommand read_command(Options& options) {
  StepCommand command;
  command.alpha = options.required_number("alpha");
  command.k = options.number("k");
  command.dE = options.number("dE", 0.0);
  return command;
}

void push_fixed_point(lua_State* L, const FixedPoint& p) {
  push_record(L, {{"y", p.y}, {"vx", p.vx}, {"slope", p.slope}});
  lua_pushboolean(L, p.stable);
  lua_setfield(L, -2, "stable");
}

int model_step(lua_State* L) {
  auto [model, fn] = self(L, "step");
  Options options(L, 2);
  Apex start{options.number("x", 0.0), options.required_number("y"), options.required_number("vx")};
  StepCommand command = read_command(options);
  auto terrain = read_model_terrain(options, model);
  options.finish();
  push_step_result(L, model.step(start, command, *terrain));
  return 1;
}

int model_trajectory(lua_State* L) {
  auto [model, fn] = self(L, "trajectory");
  Options options(L, 2);
  Apex start{options.number("x", 0.0), options.required_number("y"), options.required_number("vx")};
  double steps = options.number("steps", 1);
  if (steps != std::floor(steps) || steps < 1 || steps > 1e6)
    throw InputError("steps", "a whole number in [1, 1e6]", format_number(steps));
  double dt = options.number("dt", 1e-3);
  auto terrain = read_model_terrain(options, model);
  RunCommands commands(options, start, *terrain, static_cast<int>(steps));
  options.finish();
  TrajectoryResult result =
      run_trajectory(model, start, commands.law(), static_cast<int>(steps), *terrain, dt);
  push_trace(L, std::move(result.trace));
  push_run_outcome(L, result.ok, result.failure, result.detail, result.hop);
  lua_createtable(L, static_cast<int>(result.steps.size()), 0);
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    push_step_result(L, result.steps[i]);
    commands.set_hop_fields(L, i);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setfield(L, -2, "hops");
  if (result.failure == Failure::interrupted) {
    lua_pushvalue(L, -2);
    lua_setfield(L, -2, "trace");  // hop.interrupted_run holds the trace too
  }
  raise_if_interrupted(L, result.failure, result.hop);
  return 2;
}

int model_apex_map(lua_State* L) {
  auto [model, fn] = self(L, "apex_map");
  double y = check_number(L, 2, "y");
  Options options(L, 3);
  StepCommand command = read_command(options);
  double E = options.required_number("E");
  auto terrain = read_model_terrain(options, model);
  options.finish();
  ApexMapResult r = apex_map(model, y, E, command, *terrain);
  if (!r.ok) {
    lua_pushnil(L);
    lua_pushstring(L, (std::string(failure_name(r.failure)) + ": " + r.detail).c_str());
    return 2;
  }
  lua_pushnumber(L, r.y);
  lua_pushnumber(L, r.vx);
  return 2;
}

// y range of a scan at energy E: [l0 cos(alpha), E/(m g)] on flat ground unless given.
std::pair<double, double> read_height_range(Options& options, const StepModel& model, double alpha,
                                            double E) {
  double touchdown_height = model.touchdown_length() * std::cos(alpha);
  double top = E / (model.mass() * model.gravity());
  return {options.number("y_min", touchdown_height), options.number("y_max", top)};
}

int read_count(Options& options, const char* key, int fallback) {
  double n = options.number(key, fallback);
  if (n != std::floor(n) || n < 2 || n > 1e6)
    throw InputError(key, "a whole number in [2, 1e6]", format_number(n));
  return static_cast<int>(n);
}

// The options of a scan over apex heights (fixed points, basins).
struct HeightScan {
  StepCommand command;
  double E, y_min, y_max;
  int n;
  std::shared_ptr<const Terrain> terrain;
};

HeightScan read_height_scan(Options& options, const StepModel& model) {
  HeightScan scan;
  scan.command = read_command(options);
  scan.E = options.required_number("E");
  std::tie(scan.y_min, scan.y_max) = read_height_range(options, model, scan.command.alpha, scan.E);
  scan.n = read_count(options, "n", 200);
  scan.terrain = read_model_terrain(options, model);
  options.finish();
  return scan;
}

int model_fixed_points(lua_State* L) {
  auto [model, fn] = self(L, "fixed_points");
  Options options(L, 2);
  HeightScan s = read_height_scan(options, model);
  auto points = fixed_points(model, s.command, s.E, s.y_min, s.y_max, s.n, *s.terrain);
  lua_createtable(L, static_cast<int>(points.size()), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    push_fixed_point(L, points[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  return 1;
}

// {alpha|k = , slope =, stable =, solutions = {...}} for the first solution, or nil, reason.
int push_periodic(lua_State* L, const std::vector<PeriodicSolution>& solutions, const char* key,
                  const std::string& range) {
  if (solutions.empty()) {
    lua_pushnil(L);
    lua_pushstring(L, ("no periodic " + std::string(key) + " in " + range).c_str());
    return 2;
  }
  auto push_solution = [&](const PeriodicSolution& s) {
    push_record(L, {{key, s.value}, {"slope", s.slope}});
    lua_pushboolean(L, s.stable);
    lua_setfield(L, -2, "stable");
  };
  push_solution(solutions.front());
  lua_createtable(L, static_cast<int>(solutions.size()), 0);
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    push_solution(solutions[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setfield(L, -2, "solutions");
  return 1;
}

std::string range_text(double lo, double hi) {
  return "[" + format_number(lo) + ", " + format_number(hi) + "]";
}

int model_periodic_alpha(lua_State* L) {
  auto [model, fn] = self(L, "periodic_alpha");
  Options options(L, 2);
  Apex apex{0.0, options.required_number("y"), options.required_number("vx")};
  double alpha_min = options.number("alpha_min", M_PI / 180);
  double alpha_max = options.number("alpha_max", M_PI / 3);
  int n = read_count(options, "n", 64);
  StepCommand base;
  base.k = options.number("k");
  auto terrain = read_model_terrain(options, model);
  options.finish();
  auto solutions = periodic_alpha(model, apex, alpha_min, alpha_max, *terrain, n, base);
  return push_periodic(L, solutions, "alpha", range_text(alpha_min, alpha_max) + " rad");
}

int model_periodic_k(lua_State* L) {
  auto [model, fn] = self(L, "periodic_k");
  Options options(L, 2);
  Apex apex{0.0, options.required_number("y"), options.required_number("vx")};
  double alpha = options.required_number("alpha");
  double k_min = options.number("k_min", model.stiffness() / 10);
  double k_max = options.number("k_max", model.stiffness() * 10);
  int n = read_count(options, "n", 64);
  auto terrain = read_model_terrain(options, model);
  options.finish();
  auto solutions = periodic_k(model, apex, alpha, k_min, k_max, *terrain, n);
  return push_periodic(L, solutions, "k", range_text(k_min, k_max) + " N/m");
}

int model_basin(lua_State* L) {
  auto [model, fn] = self(L, "basin");
  Options options(L, 2);
  HeightScan s = read_height_scan(options, model);
  auto basins = basin(model, s.command, s.E, s.y_min, s.y_max, s.n, *s.terrain);
  lua_createtable(L, static_cast<int>(basins.size()), 0);
  for (std::size_t i = 0; i < basins.size(); ++i) {
    push_fixed_point(L, basins[i].fixed_point);
    set_number(L, "lower", basins[i].lower);
    set_number(L, "upper", basins[i].upper);
    set_number(L, "measure", basins[i].measure);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  return 1;
}

// One row per fixed point of each (alpha, k) cell; a cell without any gives one row of NaN.
int model_stability_map(lua_State* L) {
  auto [model, fn] = self(L, "stability_map");
  Options options(L, 2);
  StabilityMapSpec spec;
  spec.alpha_min = options.required_number("alpha_min");
  spec.alpha_max = options.required_number("alpha_max");
  spec.n_alpha = read_count(options, "n_alpha", 20);
  spec.k_min = options.required_number("k_min");
  spec.k_max = options.required_number("k_max");
  spec.n_k = read_count(options, "n_k", 20);
  spec.E = options.required_number("E");
  spec.y_min = options.required_number("y_min");
  spec.y_max = options.required_number("y_max");
  spec.n_heights = read_count(options, "n", 200);
  double threads = options.number("threads", 0);
  if (threads != std::floor(threads) || threads < 0 || threads > 1024)
    throw InputError("threads", "a whole number >= 0 (0: every core)", format_number(threads));
  spec.threads = static_cast<int>(threads);
  auto terrain = read_model_terrain(options, model);
  options.finish();
  StabilityMap map = stability_map(model, spec, *terrain);
  Trace trace({"alpha", "k", "E", "y", "vx", "slope", "stable", "n_fixed"});
  for (std::size_t i = 0; i < map.alpha.size(); ++i)
    for (std::size_t j = 0; j < map.k.size(); ++j) {
      const auto& points = map.at(static_cast<int>(i), static_cast<int>(j));
      double count = static_cast<double>(points.size());
      if (points.empty()) trace.push({map.alpha[i], map.k[j], spec.E, NAN, NAN, NAN, NAN, 0.0});
      for (const auto& p : points)
        trace.push(
            {map.alpha[i], map.k[j], spec.E, p.y, p.vx, p.slope, p.stable ? 1.0 : 0.0, count});
    }
  trace.metadata()["model"] = model.parameters();
  push_trace(L, std::move(trace));
  return 1;
}

int model_params(lua_State* L) {
  auto [model, fn] = self(L, "params");
  push_json(L, model.parameters());
  return 1;
}

int model_tostring(lua_State* L) {
  StepModel& model = check_model(L, 1, "model");
  std::string text = "hop." + model.name() + "(";
  bool first = true;
  const nlohmann::json parameters = model.parameters();
  for (const auto& [key, value] : parameters.items()) {
    if (value.is_structured() || value.is_null()) continue;
    text += (first ? "" : ", ") + key + "=" +
            (value.is_string() ? value.get<std::string>() : value.dump());
    first = false;
  }
  lua_pushstring(L, (text + ")").c_str());
  return 1;
}

const std::vector<Method>& model_methods() {
  static const std::vector<Method> methods = {
      {"step",
       protected_function<model_step>,
       {"m:step{y=, vx=, alpha=, x=0, k=, dE=0, terrain=0} -> {ok=, y=, vx=, x=, ...}",
        "one apex-to-apex step; ok=false with failure= and reason= when it falls"}},
      {"trajectory",
       protected_function<model_trajectory>,
       {"m:trajectory{y=, vx=, alpha=number|function(hop, apex), steps=1, dt=1e-3, k=, "
        "terrain=0} -> trace, result",
        "run steps hops, sampled every dt and at each event; result.hops has each apex"}},
      {"apex_map",
       protected_function<model_apex_map>,
       {"m:apex_map(y, {alpha=, E=, k=, terrain=0}) -> y_next, vx_next | nil, reason",
        "the apex return map P(y) at energy level E (J)"}},
      {"fixed_points",
       protected_function<model_fixed_points>,
       {"m:fixed_points{alpha=, E=, y_min=l0 cos(alpha), y_max=E/(m g), n=200, k=} -> "
        "{{y=, vx=, slope=, stable=}, ...}",
        "every fixed point of the apex map in the range, with its slope dy_{i+1}/dy_i"}},
      {"periodic_alpha",
       protected_function<model_periodic_alpha>,
       {"m:periodic_alpha{y=, vx=, alpha_min=1 deg, alpha_max=60 deg, k=} -> {alpha=, slope=, "
        "stable=, solutions=} | nil, reason",
        "the angle of attack that makes this apex a fixed point"}},
      {"periodic_k",
       protected_function<model_periodic_k>,
       {"m:periodic_k{y=, vx=, alpha=, k_min=k/10, k_max=10 k} -> {k=, slope=, stable=, "
        "solutions=} | nil, reason",
        "the leg stiffness that makes this apex a fixed point"}},
      {"basin",
       protected_function<model_basin>,
       {"m:basin{alpha=, E=, y_min=, y_max=, n=200, k=} -> {{y=, slope=, lower=, upper=, "
        "measure=}, ...}",
        "for each stable fixed point, the apex heights whose iterates return to it"}},
      {"stability_map",
       protected_function<model_stability_map>,
       {"m:stability_map{alpha_min=, alpha_max=, n_alpha=20, k_min=, k_max=, n_k=20, E=, y_min=, "
        "y_max=, n=200, threads=0} -> trace",
        "fixed points of every (alpha, k) cell on every core (threads=0); one row per fixed "
        "point: alpha, k, E, y, vx, slope, stable, n_fixed"}},
      {"params",
       protected_function<model_params>,
       {"m:params() -> table", "the model's parameters"}},
  };
  return methods;
}

}  // namespace

void push_event(lua_State* L, const EventState& e) {
  push_record(L, {{"t", e.t},
                  {"x", e.x},
                  {"y", e.y},
                  {"vx", e.vx},
                  {"vy", e.vy},
                  {"foot_x", e.foot_x},
                  {"foot_y", e.foot_y}});
}

// {ok=true, y=, vx=, x=, ...} or {ok=false, failure=, reason=}
void push_step_result(lua_State* L, const StepResult& r) {
  lua_createtable(L, 0, 12);
  lua_pushboolean(L, r.ok);
  lua_setfield(L, -2, "ok");
  if (!r.ok) {
    lua_pushstring(L, failure_name(r.failure));
    lua_setfield(L, -2, "failure");
    lua_pushstring(L, r.detail.c_str());
    lua_setfield(L, -2, "reason");
    return;
  }
  set_number(L, "x", r.apex.x);
  set_number(L, "y", r.apex.y);
  set_number(L, "vx", r.apex.vx);
  set_number(L, "stance_time", r.stance_time);
  set_number(L, "flight_time", r.flight_time);
  set_number(L, "dl", r.dl);
  set_number(L, "loss", r.loss);
  set_number(L, "l0_stance", r.l0_stance);
  push_event(L, r.touchdown);
  lua_setfield(L, -2, "touchdown");
  push_event(L, r.liftoff);
  lua_setfield(L, -2, "liftoff");
}

void define_model_class(lua_State* L, const char* class_name, const char* prefix,
                        const FunctionDoc& class_doc) {
  define_class<StepModel>(L, class_name, prefix, class_doc, model_methods(),
                          protected_function<model_tostring>);
  luaL_getmetatable(L, class_name);
  lua_pushboolean(L, 1);
  lua_setfield(L, -2, kModelMarker);
  lua_pop(L, 1);
}

StepModel& push_model(lua_State* L, std::unique_ptr<StepModel> model, const char* class_name) {
  return push_object(L, std::move(model), class_name);
}

StepModel& check_model(lua_State* L, int index, const char* parameter) {
  bool is_model = false;
  if (lua_type(L, index) == LUA_TUSERDATA && lua_getmetatable(L, index)) {
    lua_getfield(L, -1, kModelMarker);
    is_model = lua_toboolean(L, -1);
    lua_pop(L, 2);
  }
  auto* box = is_model ? static_cast<detail::Box<StepModel>*>(lua_touserdata(L, index)) : nullptr;
  if (!box || !box->object) detail::type_error(L, index, parameter, "hopping model");
  return *box->object;
}

}  // namespace hoplab::lua
