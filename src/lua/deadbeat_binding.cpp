// hop.deadbeat: the dead-beat planner (src/plan) and its arguments for planned runs.
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/model_binding.hpp"
#include "hoplab/lua/planner_arg.hpp"
#include "hoplab/lua/terrain_arg.hpp"
#include "hoplab/lua/values.hpp"

namespace hoplab::lua {
namespace {

int deadbeat_new(lua_State* L) {
  Options options(L, 1);
  if (options.push("model") == LUA_TNIL)
    throw InputError("model", "given (hop.slip{...} or hop.slipic{...})", "nil");
  const StepModel& model = check_model(L, -1, "model");
  lua_pop(L, 1);
  PlannerOptions planner;
  planner.control = options.choice("control", "alpha", {"alpha", "k"}) == "alpha"
                        ? PlannerControl::alpha
                        : PlannerControl::k;
  planner.alpha_min = options.number("alpha_min", 0.5 * M_PI / 180);
  planner.alpha_max = options.number("alpha_max", 45 * M_PI / 180);
  planner.k_min = options.number("k_min", model.stiffness() / 10);
  planner.k_max = options.number("k_max", model.stiffness() * 10);
  if (planner.control == PlannerControl::k) planner.alpha = options.required_number("alpha");
  double scan = options.number("scan", planner.scan);
  if (scan != std::floor(scan) || scan < 4 || scan > 10000)
    throw InputError("scan", "a whole number in [4, 10000]", format_number(scan));
  planner.scan = static_cast<int>(scan);
  planner.closest_when_infeasible =
      options.choice("on_infeasible", "error", {"error", "closest"}) == "closest";
  planner.foothold_margin = options.number("foothold_margin", planner.foothold_margin);
  planner.y_tolerance = options.number("y_tolerance", planner.y_tolerance);
  planner.vx_tolerance = options.number("vx_tolerance", planner.vx_tolerance);
  const double lookahead = options.number("lookahead", planner.lookahead);
  if (!(lookahead == 0 || lookahead == 1 || lookahead == 2))
    throw InputError("lookahead", "0, 1 or 2 (hops)", format_number(lookahead));
  planner.lookahead = static_cast<int>(lookahead);
  if (options.has("continuity")) {
    options.push("continuity");
    if (!lua_isboolean(L, -1))
      throw InputError("continuity", "true or false", describe_value(L, -1));
    planner.continuity = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  options.finish();
  push_object(L, std::make_unique<DeadbeatPlanner>(model, planner), kDeadbeatClass);
  return 1;
}

Apex read_apex(lua_State* L, Options& options, const char* key) {
  if (options.push(key) == LUA_TNIL) throw InputError(key, "given ({y=, vx=, x=0})", "nil");
  Options apex(L, -1, false, std::string(key) + ".");
  Apex value{apex.number("x", 0.0), apex.required_number("y"), apex.required_number("vx")};
  apex.finish();
  lua_pop(L, 1);
  return value;
}

int deadbeat_plan(lua_State* L) {
  DeadbeatPlanner& planner = check_planner(L, 1);
  Options options(L, 2);
  Apex apex = read_apex(L, options, "apex");
  if (options.push("target") == LUA_TNIL)
    throw InputError("target", "given ({y=, vx= | dE=})", "nil");
  Options target_options(L, -1, false, "target.");
  CommandEntry entry;
  entry.y = target_options.required_number("y");
  entry.vx = target_options.number("vx");
  entry.dE = target_options.number("dE");
  target_options.finish();
  lua_pop(L, 1);
  std::shared_ptr<const Terrain> terrain = planner.model().default_terrain();
  if (!terrain || options.has("terrain")) terrain = read_terrain_option(options);
  const std::optional<double> near = options.number("near");
  options.finish();
  const double m = planner.model().mass(), g = planner.model().gravity();
  CommandSequence single({entry});
  HopTarget target = single.target(1, m * g * apex.y + 0.5 * m * apex.vx * apex.vx, m, g);
  push_plan(L, planner.plan(apex, target, *terrain, near));
  return 1;
}

int deadbeat_tostring(lua_State* L) {
  DeadbeatPlanner& planner = check_planner(L, 1);
  bool by_alpha = planner.options().control == PlannerControl::alpha;
  lua_pushfstring(L, "hop.Deadbeat(%s model, control %s)", planner.model().name().c_str(),
                  by_alpha ? "alpha" : "k");
  return 1;
}

}  // namespace

DeadbeatPlanner& check_planner(lua_State* L, int index) {
  return check_object<DeadbeatPlanner>(L, index, kDeadbeatClass, "planner");
}

CommandSequence read_commands(lua_State* L, int index, const Apex& start) {
  index = lua_absindex(L, index);
  if (lua_isnil(L, index)) return CommandSequence({{1, start.y, start.vx, {}}});
  if (!lua_istable(L, index))
    throw InputError("commands", "a list of {hop=, y=, vx= | dE=}", describe_value(L, index));
  std::vector<CommandEntry> entries;
  lua_Integer count = luaL_len(L, index);
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_geti(L, index, i);
    Options options(L, -1, false, "commands[" + std::to_string(i) + "].");
    double hop = options.required_number("hop");
    if (hop != std::floor(hop) || hop < 1 || hop > 1e6)
      throw InputError("commands[" + std::to_string(i) + "].hop", "a whole number >= 1",
                       format_number(hop));
    CommandEntry entry;
    entry.hop = static_cast<int>(hop);
    entry.y = options.number("y");
    entry.vx = options.number("vx");
    entry.dE = options.number("dE");
    options.finish();
    entries.push_back(entry);
    lua_pop(L, 1);
  }
  return CommandSequence(std::move(entries));
}

void push_plan(lua_State* L, const Plan& plan) {
  push_record(L, {{"alpha", plan.command.alpha},
                  {"dE", plan.command.dE},
                  {"miss", plan.miss},
                  {"foothold_x", plan.foothold_x},
                  {"edge_distance", plan.edge_distance}});
  if (plan.command.k) set_number(L, "k", *plan.command.k);
  lua_pushboolean(L, plan.feasible);
  lua_setfield(L, -2, "feasible");
  lua_pushboolean(L, plan.adjusted);
  lua_setfield(L, -2, "adjusted");
  push_record(L, {{"x", plan.predicted.x}, {"y", plan.predicted.y}, {"vx", plan.predicted.vx}});
  lua_setfield(L, -2, "predicted");
}

void open_deadbeat(lua_State* L, int hop) {
  define_class<DeadbeatPlanner>(
      L, kDeadbeatClass, "deadbeat",
      {"hop.Deadbeat",
       "dead-beat planner: before each touchdown, the alpha (or k) that brings "
       "the next apex to its target (eq. 18)"},
      {
          {"plan",
           protected_function<deadbeat_plan>,
           {"planner:plan{apex={y=, vx=, x=0}, target={y=, vx= | dE=}, terrain=0, near=} -> "
            "{alpha=, k=, dE=, predicted={y=, vx=, x=}, feasible=, adjusted=, miss=, "
            "foothold_x=, edge_distance=}",
            "plan one hop: the command that reaches the target apex height (nearest `near` "
            "among several)"}},
      },
      protected_function<deadbeat_tostring>);
  set_function(L, hop, "deadbeat", protected_function<deadbeat_new>,
               {"hop.deadbeat{model=, control=\"alpha\"|\"k\", alpha_min=0.5 deg, alpha_max=45 "
                "deg, k_min=k/10, k_max=10 k, alpha= (control k), on_infeasible=\"error\"|"
                "\"closest\", scan=32, foothold_margin=0, y_tolerance=0, vx_tolerance=0, "
                "continuity=true, lookahead=0} -> planner",
                "dead-beat control for model:trajectory{planner=, commands=} and sim runs"});
}

}  // namespace hoplab::lua
