#include "model_binding.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "column_docs.hpp"
#include "hoplab/analysis/return_map.hpp"
#include "hoplab/analysis/sweep.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/values.hpp"
#include "hoplab/model/trajectory.hpp"
#include "parameter_options.hpp"
#include "run_commands.hpp"
#include "run_result.hpp"
#include "study_call.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

Param apex_y() {
  return number("y", "m", Param::kRequired, "apex height of the CoG");
}
Param apex_vx() {
  return number("vx", "m/s", Param::kRequired, "apex forward speed", Rule::nonnegative());
}
Param alpha_param() {
  return number("alpha", "rad", Param::kRequired,
                "angle of attack: the leg from the vertical at touchdown, + with the foot ahead",
                rules::angle_of_attack());
}
Param k_param() {
  return number("k", "N/m", "the model's", "leg stiffness of this stance", Rule::positive());
}
Param dE_param() {
  return number("dE", "J", "0", "energy added through pre-compression (SLIPic)");
}
Param energy_param() {
  return number("E", "J", Param::kRequired, "energy level m g y + m vx^2 / 2 at apex");
}
Param terrain_option() {
  return terrain_param("the model's (flat at 0)", "the ground");
}
Param count_param(const char* name, const char* fallback, const char* doc) {
  return integer(name, fallback, doc, Rule::whole(2, 1e6));
}

// The model object at 1 (the method's self).
ModelObject& self(lua_State* L) {
  return check_model(L, 1, "self");
}

StepCommand read_command(Options& options) {
  StepCommand command;
  command.alpha = options.number("alpha");
  command.k = options.optional_number("k");
  command.dE = options.number("dE");
  return command;
}

std::shared_ptr<const Terrain> read_model_terrain(lua_State* L, Options& options) {
  push_model_terrain(L, 1);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  lua_pop(L, 1);
  return terrain;
}

void push_fixed_point(lua_State* L, const FixedPoint& p) {
  push_record(L, {{"y", p.y}, {"vx", p.vx}, {"slope", p.slope}});
  set_boolean(L, "stable", p.stable);
}

const FunctionSpec& step_spec() {
  static const FunctionSpec spec{
      "m:step",
      "one apex-to-apex step: flight, touchdown, stance, lift-off, flight to the next apex",
      {number("x", "m", "0", "apex position"), apex_y(), apex_vx(), alpha_param(), k_param(),
       dE_param(), terrain_option()},
      CallShape::options,
      "a step result; ok = false with failure and reason when the step fails",
      &step_result_fields(),
      nullptr,
      "r = hop.slip{}:step{y = 0.5, vx = 2.5, alpha = hop.deg(24.3)}\nprint(r.y, r.vx)"};
  return spec;
}

int model_step(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, step_spec());
  Apex start{options.number("x"), options.number("y"), options.number("vx")};
  StepCommand command = read_command(options);
  auto terrain = read_model_terrain(L, options);
  options.finish();
  push_step_result(L, model.step(*object.data, start, command, *terrain), model.mass(),
                   model.gravity());
  return 1;
}

const FunctionSpec& trajectory_spec() {
  static const std::vector<Param> params = [] {
    std::vector<Param> p = {
        number("x", "m", "0", "start apex position"),
        apex_y(),
        apex_vx(),
        integer("steps", "1", "number of hops", Rule::whole(1, 1e6)),
        number("dt", "s", "0.001", "time between trace rows", Rule::closed(1e-6, 1)),
        terrain_option()};
    for (Param& command : run_command_params()) p.push_back(command);
    return p;
  }();
  static const FunctionSpec spec{
      "m:trajectory",
      "run hops apex to apex, recording the CoG every dt and at each event",
      params,
      CallShape::options,
      "a run result (also when a hop fails: the hops and rows before it are kept)",
      &run_result_fields(),
      &hybrid_trace_columns(),
      "run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 3}\n"
      "run.trace:csv(\"slip.csv\")"};
  return spec;
}

int model_trajectory(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, trajectory_spec());
  Apex start{options.number("x"), options.number("y"), options.number("vx")};
  const int steps = options.integer("steps");
  const double dt = options.number("dt");
  auto terrain = read_model_terrain(L, options);
  RunCommands commands(options, start, *terrain, steps);
  options.finish();
  nlohmann::json call = {{"function", current_function_name(L)}, {"inputs", options.inputs()}};
  TrajectoryResult result =
      run_trajectory(model, *object.data, start, commands.law(), steps, *terrain, dt);
  result.trace.metadata()["call"] = std::move(call);
  RunOutcome outcome{result.ok, result.failure, result.detail,
                     result.ok ? 0 : static_cast<int>(result.steps.size())};
  push_run_result(
      L, outcome, result.steps.size(),
      [&](std::size_t i) {
        push_step_result(L, result.steps[i], model.mass(), model.gravity());
        commands.set_hop_fields(L, i);
      },
      std::move(result.trace), terrain);
  raise_if_interrupted(L, outcome);
  return 1;
}

const std::vector<Field>& apex_map_fields() {
  static const std::vector<Field> fields = {
      {"ok", "", "true when the step reached the next apex"},
      {"y", "m", "the next apex height"},
      {"vx", "m/s", "the next apex's forward speed"},
      {"failure, reason", "", "when not ok"},
  };
  return fields;
}

const FunctionSpec& apex_map_spec() {
  static const FunctionSpec spec{
      "m:apex_map",
      "the apex return map P(y) at energy level E (paper sec. II.B); over a list of heights, "
      "the map as a trace (columns y, y_next, vx_next, ok; NaN where the step fails)",
      {value("y", "number | list (m)", Param::kRequired,
             "apex height of the CoG, or a list of them (hop.range(a, b, n))"),
       alpha_param(), energy_param(), k_param(), dE_param(), terrain_option()},
      CallShape::options,
      "{ok=true, y=, vx=}, or {ok=false, failure=, reason=} when the step fails; a hop.Trace "
      "for a list of heights",
      &apex_map_fields(),
      nullptr,
      "p = hop.slip{}:apex_map{y = 0.5, alpha = hop.deg(24), E = 43.4}\n"
      "map = hop.slip{}:apex_map{y = hop.range(0.3, 0.6, 31), alpha = hop.deg(24), E = 43.4}"};
  return spec;
}

// The map over a list of heights: one row per height, NaN where the step fails.
Trace apex_map_trace(const StepModel& model, StepData& data, const std::vector<double>& heights,
                     double E, const StepCommand& command, const Terrain& terrain) {
  Trace trace({"y", "y_next", "vx_next", "ok"}, {"m", "m", "m/s", ""});
  for (double y : heights) {
    poll_interrupt();
    const ApexMapResult r = apex_map(model, data, y, E, command, terrain);
    const double row[] = {y, r.ok ? r.y : NAN, r.ok ? r.vx : NAN, r.ok ? 1.0 : 0.0};
    trace.push(row, 4);
  }
  return trace;
}

int model_apex_map(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, apex_map_spec());
  const bool listed = options.push("y") == LUA_TTABLE;
  lua_pop(L, 1);
  const std::vector<double> heights = number_or_list(options, "y");
  StepCommand command = read_command(options);
  const double E = options.number("E");
  auto terrain = read_model_terrain(L, options);
  options.finish();
  if (listed) {
    Trace& trace =
        push_trace(L, apex_map_trace(model, *object.data, heights, E, command, *terrain));
    trace.metadata()["call"] = {{"function", current_function_name(L)},
                                {"inputs", options.inputs()}};
    trace.metadata()["model"] = model.parameters();
    return 1;
  }
  const double y = heights.front();
  ApexMapResult r = apex_map(model, *object.data, y, E, command, *terrain);
  lua_createtable(L, 0, 3);
  set_boolean(L, "ok", r.ok);
  if (r.ok) {
    set_number(L, "y", r.y);
    set_number(L, "vx", r.vx);
  } else {
    set_string(L, "failure", failure_name(r.failure));
    set_string(L, "reason", r.detail);
  }
  return 1;
}

// The options of a scan over apex heights (fixed points, basins).
std::vector<Param> height_scan_params() {
  return {alpha_param(),
          energy_param(),
          number("y_min", "m", "l0 cos(alpha)", "lowest apex height scanned"),
          number("y_max", "m", "E / (m g)", "highest apex height scanned"),
          count_param("n", "200", "apex heights scanned"),
          k_param(),
          dE_param(),
          terrain_option()};
}

struct HeightScan {
  StepCommand command;
  double E, y_min, y_max;
  int n;
  std::shared_ptr<const Terrain> terrain;
};

HeightScan read_height_scan(lua_State* L, Options& options, const StepModel& model) {
  HeightScan scan;
  scan.command = read_command(options);
  scan.E = options.number("E");
  const double touchdown_height = model.touchdown_length() * std::cos(scan.command.alpha);
  scan.y_min = options.optional_number("y_min").value_or(touchdown_height);
  const double weight = model.mass() * model.gravity();
  const auto y_max = options.optional_number("y_max");
  // Without y_max, the scan's top is E / (m g): an E too low for the scan is the E's fault.
  if (!y_max && !(scan.E > weight * scan.y_min))
    throw InputError("E",
                     "> m g y_min = " + format_number(weight * scan.y_min) +
                         " J (an apex above the lowest height scanned)",
                     format_number(scan.E));
  scan.y_max = y_max.value_or(scan.E / weight);
  scan.n = options.integer("n");
  scan.terrain = read_model_terrain(L, options);
  options.finish();
  return scan;
}

const std::vector<Field>& fixed_point_fields() {
  static const std::vector<Field> fields = {
      {"y", "m", "apex height of the fixed point"},
      {"vx", "m/s", "its apex speed"},
      {"slope", "", "dy_{i+1}/dy_i of the apex map there"},
      {"stable", "", "true when |slope| < 1"},
  };
  return fields;
}

const FunctionSpec& fixed_points_spec() {
  static const FunctionSpec spec{
      "m:fixed_points",
      "every fixed point of the apex map between y_min and y_max, with its slope",
      height_scan_params(),
      CallShape::options,
      "a list (ascending y, possibly empty) of {y=, vx=, slope=, stable=}",
      &fixed_point_fields(),
      nullptr,
      "for _, p in ipairs(hop.slip{}:fixed_points{alpha = hop.deg(24), E = 43.4}) do\n"
      "  print(p.y, p.stable)\nend"};
  return spec;
}

int model_fixed_points(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, fixed_points_spec());
  HeightScan s = read_height_scan(L, options, model);
  auto points =
      fixed_points(model, *object.data, s.command, s.E, s.y_min, s.y_max, s.n, *s.terrain);
  lua_createtable(L, static_cast<int>(points.size()), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    push_fixed_point(L, points[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  return 1;
}

const std::vector<Field>& basin_fields() {
  static const std::vector<Field> fields = {
      {"y, vx, slope, stable", "", "the stable fixed point (as fixed_points)"},
      {"lower, upper", "m", "the interval of apex heights around it whose iterates return"},
      {"measure", "m", "total length of scanned heights that return (at least upper - lower)"},
  };
  return fields;
}

const FunctionSpec& basin_spec() {
  static const FunctionSpec spec{
      "m:basin",
      "for each stable fixed point, the apex heights whose iterates return to it",
      height_scan_params(),
      CallShape::options,
      "a list (ascending y) of {y=, vx=, slope=, stable=, lower=, upper=, measure=}",
      &basin_fields(),
      nullptr,
      "b = hop.slipic{}:basin{alpha = hop.deg(12), E = 35}"};
  return spec;
}

int model_basin(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, basin_spec());
  HeightScan s = read_height_scan(L, options, model);
  auto basins = basin(model, *object.data, s.command, s.E, s.y_min, s.y_max, s.n, *s.terrain);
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

const std::vector<Field>& periodic_fields(const char* key) {
  static const std::vector<Field> alpha = {
      {"ok", "", "true when a solution was found"},
      {"alpha", "rad", "the first (smallest) solution"},
      {"slope, stable", "", "the apex map's slope there, and |slope| < 1"},
      {"solutions", "", "every solution, ascending: {alpha=, slope=, stable=}"},
      {"failure, reason", "", "when not ok: \"no_solution\" and the range searched"},
  };
  static const std::vector<Field> k = {
      {"ok", "", "true when a solution was found"},
      {"k", "N/m", "the first (smallest) solution"},
      {"slope, stable", "", "the apex map's slope there, and |slope| < 1"},
      {"solutions", "", "every solution, ascending: {k=, slope=, stable=}"},
      {"failure, reason", "", "when not ok: \"no_solution\" and the range searched"},
  };
  return key[0] == 'a' ? alpha : k;
}

// {ok=true, alpha|k=, slope=, stable=, solutions={...}} or {ok=false, failure=, reason=}.
void push_periodic(lua_State* L, const std::vector<PeriodicSolution>& solutions, const char* key,
                   const std::string& range) {
  auto push_solution = [&](const PeriodicSolution& s) {
    push_record(L, {{key, s.value}, {"slope", s.slope}});
    set_boolean(L, "stable", s.stable);
  };
  if (solutions.empty()) {
    lua_createtable(L, 0, 3);
    set_boolean(L, "ok", false);
    set_string(L, "failure", "no_solution");
    set_string(L, "reason", "no periodic " + std::string(key) + " in " + range);
    return;
  }
  push_solution(solutions.front());
  set_boolean(L, "ok", true);
  lua_createtable(L, static_cast<int>(solutions.size()), 0);
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    push_solution(solutions[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setfield(L, -2, "solutions");
}

std::string range_text(double lo, double hi) {
  return "[" + format_number(lo) + ", " + format_number(hi) + "]";
}

const FunctionSpec& periodic_alpha_spec() {
  static const FunctionSpec spec{
      "m:periodic_alpha",
      "the angles of attack that make this apex a fixed point (same y and vx after a step)",
      {apex_y(), apex_vx(),
       number("alpha_min", "rad", "1 deg", "smallest alpha searched", rules::angle_of_attack()),
       number("alpha_max", "rad", "60 deg", "largest alpha searched", rules::angle_of_attack()),
       count_param("n", "64", "alphas scanned before refinement"), k_param(), terrain_option()},
      CallShape::options,
      "{ok=true, alpha=, slope=, stable=, solutions=}, or {ok=false, failure=, reason=}",
      &periodic_fields("alpha"),
      nullptr,
      "p = hop.slip{}:periodic_alpha{y = 0.5, vx = 2.5}\nprint(hop.todeg(p.alpha), p.stable)"};
  return spec;
}

int model_periodic_alpha(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, periodic_alpha_spec());
  Apex apex{0.0, options.number("y"), options.number("vx")};
  const double alpha_min = options.optional_number("alpha_min").value_or(M_PI / 180);
  const double alpha_max = options.optional_number("alpha_max").value_or(M_PI / 3);
  const int n = options.integer("n");
  StepCommand base;
  base.k = options.optional_number("k");
  auto terrain = read_model_terrain(L, options);
  options.finish();
  auto solutions =
      periodic_alpha(model, *object.data, apex, alpha_min, alpha_max, *terrain, n, base);
  push_periodic(L, solutions, "alpha", format_angle_range(alpha_min, alpha_max));
  return 1;
}

const FunctionSpec& periodic_k_spec() {
  static const FunctionSpec spec{
      "m:periodic_k",
      "the leg stiffnesses that make this apex a fixed point at the given alpha",
      {apex_y(), apex_vx(), alpha_param(),
       number("k_min", "N/m", "k / 10", "smallest k searched", Rule::positive()),
       number("k_max", "N/m", "10 k", "largest k searched", Rule::positive()),
       count_param("n", "64", "stiffnesses scanned (log-spaced) before refinement"),
       terrain_option()},
      CallShape::options,
      "{ok=true, k=, slope=, stable=, solutions=}, or {ok=false, failure=, reason=}",
      &periodic_fields("k"),
      nullptr,
      "p = hop.slip{}:periodic_k{y = 0.5, vx = 2.5, alpha = hop.deg(24)}"};
  return spec;
}

int model_periodic_k(lua_State* L) {
  ModelObject& object = self(L);
  const StepModel& model = *object.model;
  Options options(L, 2, periodic_k_spec());
  Apex apex{0.0, options.number("y"), options.number("vx")};
  const double alpha = options.number("alpha");
  const double k_min = options.optional_number("k_min").value_or(model.stiffness() / 10);
  const double k_max = options.optional_number("k_max").value_or(model.stiffness() * 10);
  const int n = options.integer("n");
  auto terrain = read_model_terrain(L, options);
  options.finish();
  auto solutions = periodic_k(model, *object.data, apex, alpha, k_min, k_max, *terrain, n);
  push_periodic(L, solutions, "k", range_text(k_min, k_max) + " N/m");
  return 1;
}

const std::vector<Field>& stability_map_columns() {
  static const std::vector<Field> columns = {
      {"alpha", "rad", "angle of attack of the cell"},
      {"k", "N/m", "leg stiffness of the cell"},
      {"E", "J", "energy level"},
      {"y, vx", "m, m/s", "the fixed point (NaN in a cell without one)"},
      {"slope, stable", "", "its slope and stability (1 or 0)"},
      {"n_fixed", "", "fixed points in the cell"},
  };
  return columns;
}

const FunctionSpec& stability_map_spec() {
  static const std::vector<Param> params = [] {
    std::vector<Param> p = option_params(parameter_table<StabilityMapSpec>());
    p.push_back(terrain_option());
    for (Param& engine : study_params()) p.push_back(engine);
    return p;
  }();
  static const FunctionSpec spec{
      "m:stability_map",
      "fixed points of every (alpha, k) cell: hop.sweep over an evenly spaced grid without "
      "basins (every core, MPI ranks, checkpoints); the result is the same for any number of "
      "workers or ranks",
      params,
      CallShape::options,
      "a hop.Trace with one row per fixed point of each cell (a cell without any: one row of "
      "NaN), and the list of failed cells",
      &study_failure_fields(),
      &stability_map_columns(),
      "tr = hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.5, k_min = 3000,\n"
      "  k_max = 6000, E = 35, y_min = 0.27, y_max = 0.6}"};
  return spec;
}

int model_stability_map(lua_State* L) {
  const StepModel& model = *self(L).model;
  Options options(L, 2, stability_map_spec());
  StabilityMapSpec map;
  read_fields(options, parameter_table<StabilityMapSpec>(), map);
  StudyCall call = read_study_call(options);
  auto terrain = read_model_terrain(L, options);
  options.finish();
  const SweepSpec spec = stability_map_sweep(model, map);
  const Study study = sweep_study(spec, *terrain);
  return run_study_call(L, options, study, std::move(call), [&](const StudyResult& result) {
    return sweep_trace(spec, study, result);
  });
}

const FunctionSpec& params_spec() {
  static const FunctionSpec spec{"m:params",
                                 "the model's parameters",
                                 {},
                                 CallShape::positional,
                                 "a table of the parameters (as in CSV sidecars)"};
  return spec;
}

int model_params(lua_State* L) {
  push_json(L, self(L).model->parameters());
  return 1;
}

// "hop.Slip(m=5.4, k=4000, ...)": the class name and the scalar parameters, as Lua prints them.
int model_tostring(lua_State* L) {
  const StepModel& model = *self(L).model;
  luaL_getmetafield(L, 1, "__name");
  std::string text = std::string(lua_tostring(L, -1)) + "(";
  bool first = true;
  const nlohmann::json parameters = model.parameters();
  for (const auto& [key, item] : parameters.items()) {
    if (item.is_structured() || item.is_null()) continue;
    std::string shown;
    if (item.is_string())
      shown = item.get<std::string>();
    else if (item.is_number())
      shown = display_number(item.get<double>());
    else
      shown = item.dump();
    text += (first ? "" : ", ") + key + "=" + shown;
    first = false;
  }
  lua_pushstring(L, (text + ")").c_str());
  return 1;
}

const std::vector<Method>& model_methods() {
  static const std::vector<Method> methods = {
      {"step", protected_function<model_step>, &step_spec()},
      {"trajectory", protected_function<model_trajectory>, &trajectory_spec()},
      {"apex_map", protected_function<model_apex_map>, &apex_map_spec()},
      {"fixed_points", protected_function<model_fixed_points>, &fixed_points_spec()},
      {"periodic_alpha", protected_function<model_periodic_alpha>, &periodic_alpha_spec()},
      {"periodic_k", protected_function<model_periodic_k>, &periodic_k_spec()},
      {"basin", protected_function<model_basin>, &basin_spec()},
      {"stability_map", protected_function<model_stability_map>, &stability_map_spec()},
      {"params", protected_function<model_params>, &params_spec()},
  };
  return methods;
}

}  // namespace

void define_model_class(lua_State* L, const ClassSpec& spec, const char* prefix) {
  define_class<ModelObject>(L, spec, prefix, model_methods(), protected_function<model_tostring>);
}

ModelObject& push_model(lua_State* L, std::shared_ptr<const StepModel> model,
                        const char* class_name, int terrain_index) {
  if (terrain_index != 0) terrain_index = lua_absindex(L, terrain_index);
  auto object = std::make_unique<ModelObject>();
  object->data = model->make_data();
  object->model = std::move(model);
  ModelObject& pushed = push_object(L, std::move(object), class_name, 1);
  if (terrain_index != 0) {
    lua_pushvalue(L, terrain_index);
    lua_setiuservalue(L, -2, 1);
  }
  return pushed;
}

ModelObject& check_model(lua_State* L, int index, const char* parameter) {
  return check_object<ModelObject>(L, index, "hopping model", parameter);
}

void push_model_terrain(lua_State* L, int index) {
  if (lua_type(L, index) == LUA_TUSERDATA)
    lua_getiuservalue(L, index, 1);  // nil when the object has no default terrain
  else
    lua_pushnil(L);
}

}  // namespace hoplab::lua
