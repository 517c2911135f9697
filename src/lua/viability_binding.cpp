// hop.viability: the state-action map of a model over grids of apex states, actions and ground
// disturbances (a study of the cell engine), and its viability analysis (analysis/viability.hpp)
// as traces and results.
#include <chrono>
#include <cmath>

#include "bindings.hpp"
#include "column_docs.hpp"
#include "hoplab/analysis/viability.hpp"
#include "hoplab/analysis/viability_study.hpp"
#include "hoplab/analysis/viability_trace.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "model_binding.hpp"
#include "study_call.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const std::vector<Param>& state_fields() {
  static const std::vector<Param> fields = {
      value("y", "list (m)", "none",
            "apex heights (with E: at that energy level; with vx: (y, vx))"),
      value("s", "list", "none", "normalized heights s = m g y / E, in (0, 1] (with E)")};
  return fields;
}

const std::vector<Param>& action_fields() {
  static const std::vector<Param> fields = {
      value("alpha", "list (rad)", Param::kRequired, "angles of attack, in (-pi/2, pi/2)"),
      value("k", "list (N/m)", "none", "leg stiffnesses: actions alpha x k"),
      value("dE", "list (J)", "none",
            "energy changes through pre-compression (SLIPic, the ODE leg; states (y, vx))")};
  return fields;
}

const std::vector<Param>& target_fields() {
  static const std::vector<Param> fields = {
      number("y", "m", "none", "target apex height (y states and (y, vx) states)"),
      number("s", "", "none", "target normalized height (s states)"),
      number("vx", "m/s", "none", "target apex speed ((y, vx) states)")};
  return fields;
}

const std::vector<Field>& viability_fields() {
  static const std::vector<Field> fields = {
      {"pairs", "", "a hop.Trace with one row per state-action pair (columns below)"},
      {"states", "", "a hop.Trace with one row per state"},
      {"kernel_size, viable_pairs", "",
       "states in the viability kernel, viable state-action pairs"},
      {"kernel_lower, kernel_upper", "", "the kernel's lowest and highest y or s (NaN if empty)"},
      {"iterations", "", "rounds of the fixed-point iteration, the last one included"},
      {"robust", "",
       "per distinct |d| > 0 of terrain_disturbance: {range = r (m), pairs =, states =, kernel =} "
       "(pairs and states tolerating |d| <= r at the next stance; the robust kernel's size)"},
      {"failures", "", "{[code] = name} of the failure column (for hop.plot's label =)"},
      {"refused", "", "transitions whose command the model refused from that apex"},
      {"refusal", "", "with refused > 0: the model's reason for the first one"},
      {"capture", "", "with target: |C_n| for n = 1 .. capture_steps"},
      {"failed_cells", "",
       "states whose cell raised (on_error = \"record\"): {cell =, state =, "
       "message =}"},
      {"rule", "", "the grid rule used"},
      {"seconds", "s", "wall time of the map (the steps)"},
  };
  return fields;
}

const FunctionSpec& viability_spec() {
  static const std::vector<Param> params = [] {
    std::vector<Param> p = {
        value("model", "hopping model", Param::kRequired, "the model (SLIP, SLIPic, sim:model())"),
        table("state", &state_fields(), Param::kRequired,
              "the state grid: {y = list} | {s = list}"),
        number("E", "J", "none", "energy level of y or s states", Rule::positive()),
        value("vx", "list (m/s)", "none", "apex speeds: states (y, vx) instead of an energy level"),
        table("action", &action_fields(), Param::kRequired,
              "the action grid: {alpha =} | {alpha =, k =} | {alpha =, dE =}"),
        value("terrain_disturbance", "list (m)", "{0}",
              "ground offsets of the next stance (must contain 0): robustness to the terrain"),
        choice("rule", "next_cell", {"next_cell", "conservative", "vibly"},
               "how a next state lands on the grid: the nearest cell, every bracketing cell, or "
               "vibly's (bracketing, a state above the last grid value on that value)"),
        table("target", &target_fields(), "none", "a target apex: N-step capture sets"),
        integer("capture_steps", "5", "N of the largest capture set", Rule::whole(1, 1000)),
        number("x", "m", "0", "apex x of every step (matters on a terrain)"),
        terrain_param("the model's (flat at 0)", "the nominal ground")};
    for (Param& engine : study_params()) p.push_back(engine);
    return p;
  }();
  static const FunctionSpec spec{
      "hop.viability",
      "viability of a model (Zaytsev, Heim and Sproewitz): the state-action map over apex "
      "states, actions and ground disturbances, the viability kernel, the viable pairs, their "
      "measures, N-step capture sets and the disturbance range each state tolerates; through "
      "the cell engine (every core, checkpoints, the same result for any worker count)",
      params,
      CallShape::options,
      "a table of results and two traces",
      &viability_fields(),
      &viability_trace_columns(),
      "v = hop.viability{model = hop.slip{}, state = {s = hop.range(0.5, 0.95, 10)}, E = 35,\n"
      "                  action = {alpha = hop.range(hop.deg(15), hop.deg(35), 11)}}\n"
      "print(v.kernel_size, v.kernel_lower, v.kernel_upper)"};
  return spec;
}

// A number or a list of numbers; empty when absent.
std::vector<double> read_list(Options& options, const char* key) {
  lua_State* L = options.state();
  const int type = options.push(key);
  std::vector<double> values;
  if (type == LUA_TNUMBER)
    values.push_back(check_number(L, -1, options.prefix() + key));
  else if (type != LUA_TNIL)
    values = check_number_list(L, -1, options.prefix() + key);
  lua_pop(L, 1);
  return values;
}

StateGrid read_states(Options& options) {
  Options state = options.table("state");
  StateGrid grid;
  const bool has_y = state.has("y"), has_s = state.has("s");
  if (has_y == has_s)
    throw InputError("state", "{y = list} or {s = list} (one of them)", has_y ? "both" : "neither");
  grid.first = read_list(state, has_y ? "y" : "s");
  state.finish();
  grid.speed = read_list(options, "vx");
  const std::optional<double> E = options.optional_number("E");
  if (options.has("vx")) {
    if (E)
      throw InputError("E", "absent with vx = (states (y, vx) have no one energy level)",
                       format_number(*E));
    if (has_s)
      throw InputError("state.s", "used with E = (s = m g y / E needs one energy level)",
                       "states (s, vx)");
    grid.kind = StateKind::height_speed;
    if (grid.speed.empty()) throw InputError("vx", "a non-empty list", "an empty list");
    return grid;
  }
  if (!E) throw InputError("E", "given (or vx = hop.range(...) for states (y, vx))", "nil");
  grid.kind = has_s ? StateKind::normalized_height : StateKind::height;
  grid.E = *E;
  return grid;
}

ActionGrid read_actions(Options& options) {
  Options action = options.table("action");
  ActionGrid grid;
  if (!action.has("alpha")) throw InputError("action.alpha", "given (a list of angles)", "nil");
  grid.alpha = read_list(action, "alpha");
  const bool has_k = action.has("k"), has_dE = action.has("dE");
  if (has_k && has_dE)
    throw InputError("action", "{alpha =}, {alpha =, k =} or {alpha =, dE =}", "both k and dE");
  if (has_k || has_dE) {
    grid.kind = has_k ? ActionKind::alpha_k : ActionKind::alpha_dE;
    grid.second = read_list(action, has_k ? "k" : "dE");
  }
  action.finish();
  return grid;
}

// The target's grid coordinates, in the keys of the state grid.
std::optional<std::array<double, 2>> read_target(Options& options, const StateGrid& grid) {
  if (!options.has("target")) return std::nullopt;
  Options target = options.table("target");
  const char* first = grid.first_name();
  const bool speed = grid.kind == StateKind::height_speed;
  auto value = [&](const char* key) {
    const std::optional<double> v = target.optional_number(key);
    if (!v) throw InputError(std::string("target.") + key, "given for these states", "nil");
    return *v;
  };
  std::array<double, 2> c = {value(first), speed ? value("vx") : 0.0};
  for (const char* key : {"y", "s", "vx"}) {
    const bool used = std::string(key) == first || (speed && std::string(key) == "vx");
    if (!used && target.has(key))
      throw InputError(std::string("target.") + key,
                       std::string("absent: the states are ") + (speed ? "(y, vx)" : first),
                       format_number(*target.optional_number(key)));
  }
  target.finish();
  return c;
}

// The lowest and highest first coordinate (y or s) of the kernel's states, NaN when empty.
std::pair<double, double> kernel_bounds(const StateActionMap& map, const Kernel& kernel) {
  double lo = NAN, hi = NAN;
  for (std::size_t s = 0; s < map.state_count(); ++s) {
    if (!kernel.inside[s]) continue;
    const double v = map.states().coordinates(s)[0];
    if (!(v >= lo)) lo = v;
    if (!(v <= hi)) hi = v;
  }
  return {lo, hi};
}

void push_robust(lua_State* L, const TerrainRobustness& robustness) {
  lua_createtable(L, static_cast<int>(robustness.sets.size()), 0);
  for (std::size_t i = 0; i < robustness.sets.size(); ++i) {
    const RobustSet& set = robustness.sets[i];
    lua_createtable(L, 0, 4);
    set_number(L, "range", set.range);
    set_integer(L, "pairs", static_cast<long long>(set.pairs));
    set_integer(L, "states", static_cast<long long>(set.states));
    set_integer(L, "kernel", static_cast<long long>(set.kernel.size));
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

// capture[n] = |C_n| for n = 1 .. N.
void push_capture(lua_State* L, const ViabilityResult& r, int steps) {
  lua_createtable(L, steps, 0);
  for (int n = 1; n <= steps; ++n) {
    long long count = 0;
    for (int c : r.capture) count += c >= 0 && c <= n;
    lua_pushinteger(L, count);
    lua_rawseti(L, -2, n);
  }
}

// The traces, with the model and the call in their metadata (the pairs filled on `workers`).
void push_traces(lua_State* L, const Options& options, const StepModel& model,
                 const StateActionMap& map, const ViabilityResult& r, const StudyResult& study,
                 int workers) {
  Trace traces[] = {viability_pair_trace(map, r, workers), viability_state_trace(map, r)};
  for (Trace& trace : traces) {
    trace.metadata()["model"] = model.parameters();
    trace.metadata()["call"] = call_record(L, options);
    record_trusted_resume(trace, study);
    push_trace(L, std::move(trace));
  }
  lua_setfield(L, -3, "states");
  lua_setfield(L, -2, "pairs");
}

void push_results(lua_State* L, const Options& options, const ViabilityProblem& problem,
                  const StateActionMap& map, const ViabilityResult& r, const StudyResult& study,
                  int capture_steps, int workers) {
  lua_createtable(L, 0, 16);
  push_traces(L, options, *problem.model, map, r, study, workers);
  set_integer(L, "kernel_size", static_cast<long long>(r.kernel.size));
  set_integer(L, "viable_pairs", static_cast<long long>(r.viable_pairs));
  const auto [lo, hi] = kernel_bounds(map, r.kernel);
  set_number(L, "kernel_lower", lo);
  set_number(L, "kernel_upper", hi);
  set_integer(L, "iterations", r.kernel.iterations);
  push_robust(L, r.robustness);
  lua_setfield(L, -2, "robust");
  lua_createtable(L, 0, 4);
  for (const auto& [code, name] : outcome_names(map, r)) {
    lua_pushstring(L, name.c_str());
    lua_rawseti(L, -2, code);
  }
  lua_setfield(L, -2, "failures");
  set_integer(L, "refused", static_cast<long long>(r.refused));
  if (r.refused > 0) set_string(L, "refusal", refusal_reason(problem, map));
  if (!r.capture.empty()) {
    push_capture(L, r, capture_steps);
    lua_setfield(L, -2, "capture");
  }
  set_string(L, "rule", grid_rule_name(r.rule));
}

int viability(lua_State* L) {
  Options options(L, 1, viability_spec());
  options.push("model");
  const int model_index = lua_gettop(L);
  ViabilityProblem problem;
  problem.model = check_model(L, model_index, "model").model.get();
  problem.states = read_states(options);
  problem.actions = read_actions(options);
  if (options.has("terrain_disturbance"))
    problem.disturbances = read_list(options, "terrain_disturbance");
  ViabilitySettings settings;
  settings.rule = grid_rule_from_name(options.choice("rule"));
  settings.target = read_target(options, problem.states);
  settings.capture_steps = options.integer("capture_steps");
  problem.x = options.number("x");
  StudyCall call = read_study_call(options);
  push_model_terrain(L, model_index);
  problem.terrain = read_terrain_option(options, lua_gettop(L));
  options.finish();

  const Study study = viability_study(problem);
  const int workers = worker_count(call.engine.workers);
  const auto start = std::chrono::steady_clock::now();
  const StudyResult result =
      run_complete_study(L, options, study, std::move(call),
                         [&](const StudyResult& r) { return study_trace(study, r); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const StateActionMap map = state_action_map(problem, result);
  const ViabilityResult analysis = analyze_viability(map, settings);
  push_results(L, options, problem, map, analysis, result, settings.capture_steps, workers);
  set_number(L, "seconds", seconds);
  push_study_failures(L, study, result);
  lua_setfield(L, -2, "failed_cells");
  return 1;
}

}  // namespace

void open_viability(lua_State* L, int hop) {
  set_function(L, hop, "viability", protected_function<viability>, viability_spec());
}

}  // namespace hoplab::lua
