// hop.deadbeat: the dead-beat planner (src/plan) and its arguments for planned runs.
#include <cmath>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "model_binding.hpp"
#include "planner_arg.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const FunctionSpec& deadbeat_spec() {
  static const FunctionSpec spec{
      "hop.deadbeat",
      "a dead-beat planner (paper sec. II.H, eq. 18): before each touchdown, the alpha (or k) "
      "that brings the next apex to its target, planned with the model",
      {value("model", "hopping model", Param::kRequired,
             "the model that plans (hop.slip, hop.slipic, sim:model())"),
       choice("control", "alpha", {"alpha", "k"}, "what the planner chooses"),
       number("alpha_min", "rad", "0.5 deg", "smallest alpha searched", rules::angle_of_attack()),
       number("alpha_max", "rad", "45 deg", "largest alpha searched", rules::angle_of_attack()),
       number("k_min", "N/m", "k / 10", "smallest k searched (control = \"k\")", Rule::positive()),
       number("k_max", "N/m", "10 k", "largest k searched (control = \"k\")", Rule::positive()),
       number("alpha", "rad", "required with control = \"k\"", "the fixed angle of attack",
              rules::angle_of_attack()),
       integer("scan", "32", "values scanned before refinement", Rule::whole(4, 10000)),
       choice("on_infeasible", "error", {"error", "closest"},
              "an unreachable target: an error, or the closest plan flagged feasible = false"),
       number("foothold_margin", "m", "0",
              "least distance of a foothold from every riser and step edge (0: any foothold)",
              Rule::closed(0, 1)),
       number("swing_clearance", "m", "0",
              "the lifted-off foot, its path taken to rise at 45 deg from the foothold, must pass "
              "every step up this far above its top (0: no such rule; docs/PLANNING.md)",
              Rule::closed(0, 1)),
       number("y_tolerance", "m", "0",
              "apex height the planner may give up to find a foothold (flags the plan adjusted)",
              Rule::closed(0, 1)),
       number("vx_tolerance", "m/s", "0",
              "apex speed it may give up, through the hop's dE (flags the plan adjusted)",
              Rule::closed(0, 10)),
       integer("lookahead", "0",
               "hops ahead whose plans must exist too (a quarter of each tolerance held back)",
               Rule::whole(0, 2)),
       integer("horizon", "1",
               "hops planned jointly, re-planned at every hop: the first hop of the least-cost "
               "controls over that many hops (docs/PLANNING.md); 1: each hop alone",
               Rule::whole(1, kMaxHorizon)),
       number("sensing_horizon", "m", "none",
              "how far ahead of the CoG the planner knows the ground; beyond, the last known "
              "height, flat (none: all of it)",
              Rule::positive()),
       number("terrain_noise", "m", "0",
              "standard deviation of the planner's map error: each step's height offset by a "
              "normal deviate (the run steps on the true ground)",
              Rule::closed(0, 1)),
       integer("noise_seed", "1", "seed of the map error's deviates", Rule::whole(0, 9e15)),
       number("noise_margin", "", "0",
              "robust plans on a noisy map (standard deviations): footholds clear by "
              "foothold_margin + noise_margin * terrain_noise * |vx / vy| of the foot at "
              "touchdown, else the plain margin's plan (0: off)",
              Rule::closed(0, 10)),
       boolean("continuity", "true",
               "in a run, of several plans the one nearest the previous hop's control; false: "
               "the smallest")},
      CallShape::options,
      "a hop.Deadbeat planner (its model's terrain is its default terrain)",
      nullptr,
      nullptr,
      "planner = hop.deadbeat{model = hop.slipic{}}\n"
      "p = planner:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}}"};
  return spec;
}

int deadbeat_new(lua_State* L) {
  Options options(L, 1, deadbeat_spec());
  options.push("model");
  const std::shared_ptr<const StepModel> shared = check_model(L, -1, "model").model;
  const StepModel& model = *shared;
  push_model_terrain(L, -1);
  const int terrain = lua_gettop(L);
  PlannerOptions planner;
  planner.control =
      options.choice("control") == "alpha" ? PlannerControl::alpha : PlannerControl::k;
  planner.alpha_min = options.optional_number("alpha_min").value_or(0.5 * M_PI / 180);
  planner.alpha_max = options.optional_number("alpha_max").value_or(45 * M_PI / 180);
  planner.k_min = options.optional_number("k_min").value_or(model.stiffness() / 10);
  planner.k_max = options.optional_number("k_max").value_or(model.stiffness() * 10);
  if (planner.control == PlannerControl::k) {
    auto alpha = options.optional_number("alpha");
    if (!alpha) throw InputError("alpha", "given with control = \"k\"", "nil");
    planner.alpha = *alpha;
  } else if (options.has("alpha")) {
    throw InputError("alpha", "given only with control = \"k\" (the planner chooses it)",
                     "a value");
  }
  planner.scan = options.integer("scan");
  planner.closest_when_infeasible = options.choice("on_infeasible") == "closest";
  planner.foothold_margin = options.number("foothold_margin");
  planner.swing_clearance = options.number("swing_clearance");
  planner.y_tolerance = options.number("y_tolerance");
  planner.vx_tolerance = options.number("vx_tolerance");
  planner.lookahead = options.integer("lookahead");
  planner.horizon = options.integer("horizon");
  planner.sensing_horizon = options.optional_number("sensing_horizon").value_or(INFINITY);
  planner.terrain_noise = options.number("terrain_noise");
  planner.noise_seed = static_cast<std::uint64_t>(options.integer("noise_seed"));
  planner.noise_margin = options.number("noise_margin");
  planner.continuity = options.boolean("continuity");
  options.finish();
  push_object(L, std::make_unique<DeadbeatPlanner>(shared, planner), kDeadbeatClass, 1);
  lua_pushvalue(L, terrain);
  lua_setiuservalue(L, -2, 1);
  return 1;
}

const std::vector<Param>& apex_fields() {
  static const std::vector<Param> fields = {
      number("x", "m", "0", "apex position"), number("y", "m", Param::kRequired, "apex height"),
      number("vx", "m/s", Param::kRequired, "apex speed", Rule::nonnegative())};
  return fields;
}

const std::vector<Param>& target_fields() {
  static const std::vector<Param> fields = {
      number("y", "m", Param::kRequired, "next apex height"),
      number("vx", "m/s", "none", "next apex speed (instead of dE)", Rule::nonnegative()),
      number("dE", "J", "0", "energy added in the hop (instead of vx)")};
  return fields;
}

const std::vector<Field>& plan_fields() {
  static const std::vector<Field> fields = {
      {"alpha", "rad", "the angle of attack"},
      {"k", "N/m", "the leg stiffness (the model's unless control = \"k\")"},
      {"dE", "J", "the energy the hop adds"},
      {"predicted", "", "{x=, y=, vx=}: the model's next apex with that command"},
      {"feasible", "", "false when the target was out of reach (the closest plan)"},
      {"miss", "m", "predicted y minus the target y"},
      {"adjusted", "", "true when apex height or speed was traded for a foothold"},
      {"foothold_x", "m", "where the foot touches down"},
      {"edge_distance", "m", "horizontal distance of the foothold from the nearest riser"},
      {"horizon_cost", "", "with horizon > 1: the cost of the horizon's plan (docs/PLANNING.md)"},
      {"horizon_hops", "", "with horizon > 1: how many hops of the horizon have plans"},
  };
  return fields;
}

const FunctionSpec& plan_spec() {
  static const FunctionSpec spec{
      "deadbeat:plan",
      "plan one hop: the command that brings the model from apex to target",
      {table("apex", &apex_fields(), Param::kRequired, "the start apex {x=0, y=, vx=}"),
       table("target", &target_fields(), Param::kRequired, "the next apex {y=, vx= | dE=}"),
       terrain_param("the model's (flat at 0)", "the ground"),
       number("near", "rad | N/m", "none",
              "among several roots, take the one nearest this control (no hidden memory)")},
      CallShape::options,
      "a plan",
      &plan_fields(),
      nullptr,
      "planner = hop.deadbeat{model = hop.slipic{}}\n"
      "p = planner:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}}\n"
      "print(hop.todeg(p.alpha))"};
  return spec;
}

// The start apex {x=, y=, vx=} of a plan or a crossing.
Apex read_apex(Options& options) {
  Options apex_options = options.table("apex");
  Apex apex{apex_options.number("x"), apex_options.number("y"), apex_options.number("vx")};
  apex_options.finish();
  return apex;
}

int deadbeat_plan(lua_State* L) {
  DeadbeatPlanner& planner = check_planner(L, 1);
  Options options(L, 2, plan_spec());
  const Apex apex = read_apex(options);
  Options target_options = options.table("target");
  CommandEntry entry;
  entry.y = target_options.number("y");
  entry.vx = target_options.optional_number("vx");
  entry.dE = target_options.optional_number("dE");
  target_options.finish();
  lua_getiuservalue(L, 1, 1);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  const std::optional<double> near = options.optional_number("near");
  options.finish();
  const double m = planner.model().mass(), g = planner.model().gravity();
  CommandSequence single({entry});
  HopTarget target = single.target(1, m * g * apex.y + 0.5 * m * apex.vx * apex.vx, m, g);
  push_plan(L, planner.plan(apex, target, *terrain, near), planner.model().stiffness());
  return 1;
}

const std::vector<Field>& crossing_fields() {
  static const std::vector<Field> fields = {
      {"crossable", "", "true when some sequence of the planner's hop candidates crosses"},
      {"decided", "", "false when the search budget ran out first (crossable is then false)"},
      {"hops", "", "the most hops a sequence found crosses"},
  };
  return fields;
}

const FunctionSpec& crossing_spec() {
  static const FunctionSpec spec{
      "deadbeat:crossing",
      "the terrain benchmark's oracle: could the model cross `hops` hops from apex at all, with "
      "this planner's candidates (exact roots, height and speed trades at its tolerances and "
      "margin) on every hop, toward a run's targets without commands (the apex height, dE = 0 "
      "after hop 1)? A depth-first search over every sequence",
      {table("apex", &apex_fields(), Param::kRequired, "the start apex {x=0, y=, vx=}"),
       integer("hops", Param::kRequired, "hops to cross", Rule::whole(1, 1000)),
       terrain_param("the model's (flat at 0)", "the ground"),
       integer("max_searches", "20000", "the most hops expanded before giving up (undecided)",
               Rule::whole(1, 1e7))},
      CallShape::options,
      "{crossable=, decided=, hops=}",
      &crossing_fields(),
      nullptr,
      "planner = hop.deadbeat{model = hop.slipic{}, foothold_margin = 0.03, vx_tolerance = 0.2}\n"
      "t = hop.terrain.random_steps{seed = 2, length = 10, width = 0.5, max_height = 0.06}\n"
      "print(planner:crossing{apex = {y = 0.5, vx = 2.2}, hops = 8, terrain = t}.crossable)"};
  return spec;
}

int deadbeat_crossing(lua_State* L) {
  DeadbeatPlanner& planner = check_planner(L, 1);
  Options options(L, 2, crossing_spec());
  const Apex apex = read_apex(options);
  const int hops = options.integer("hops");
  lua_getiuservalue(L, 1, 1);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  const int max_searches = options.integer("max_searches");
  options.finish();
  const DeadbeatPlanner::Crossing c =
      planner.crossing(apex, {apex.y, 0.0}, *terrain, hops, {}, max_searches);
  lua_createtable(L, 0, 3);
  set_boolean(L, "crossable", c.crossable);
  set_boolean(L, "decided", c.decided);
  set_integer(L, "hops", c.hops);
  return 1;
}

int deadbeat_tostring(lua_State* L) {
  DeadbeatPlanner& planner = check_planner(L, 1);
  bool by_alpha = planner.options().control == PlannerControl::alpha;
  lua_pushfstring(L, "hop.Deadbeat(%s model, control %s)", planner.model().name().c_str(),
                  by_alpha ? "alpha" : "k");
  return 1;
}

const std::vector<Param>& command_fields() {
  static const std::vector<Param> fields = {
      integer("hop", Param::kRequired, "the first hop this target holds for (from 1, ascending)",
              Rule::whole(1, 1e6)),
      number("y", "m", "the previous target's", "apex height to hold"),
      number("vx", "m/s", "the previous target's", "apex speed (instead of dE)",
             Rule::nonnegative()),
      number("dE", "J", "0", "energy added at that hop only (instead of vx)")};
  return fields;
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
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, index));
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_rawgeti(L, index, i);
    Options options(L, -1, command_fields(), "commands[" + std::to_string(i) + "].");
    lua_pop(L, 1);
    CommandEntry entry;
    entry.hop = options.integer("hop");
    entry.y = options.optional_number("y");
    entry.vx = options.optional_number("vx");
    entry.dE = options.optional_number("dE");
    options.finish();
    entries.push_back(entry);
  }
  return CommandSequence(std::move(entries));
}

void push_plan(lua_State* L, const Plan& plan, double default_k) {
  push_record(L, {{"alpha", plan.command.alpha},
                  {"k", plan.command.k.value_or(default_k)},
                  {"dE", plan.command.dE},
                  {"miss", plan.miss},
                  {"foothold_x", plan.foothold_x},
                  {"edge_distance", plan.edge_distance},
                  {"horizon_cost", plan.horizon_cost}});
  set_integer(L, "horizon_hops", plan.horizon_hops);
  set_boolean(L, "feasible", plan.feasible);
  set_boolean(L, "adjusted", plan.adjusted);
  push_record(L, {{"x", plan.predicted.x}, {"y", plan.predicted.y}, {"vx", plan.predicted.vx}});
  lua_setfield(L, -2, "predicted");
}

void push_infeasibility(lua_State* L, const Infeasibility& infeasibility) {
  lua_createtable(L, 0, 11);
  set_string(L, "constraint", infeasibility.constraint);
  set_string(L, "message", infeasibility.message);
  const std::pair<const char*, double> numbers[] = {
      {"apex_min", infeasibility.apex_min},
      {"apex_max", infeasibility.apex_max},
      {"foothold_min", infeasibility.foothold_min},
      {"foothold_max", infeasibility.foothold_max},
      {"y_tolerance_needed", infeasibility.y_tolerance_needed},
      {"vx_tolerance_needed", infeasibility.vx_tolerance_needed},
      {"friction_ratio", infeasibility.friction_ratio}};
  for (const auto& [name, value] : numbers)
    if (std::isfinite(value)) set_number(L, name, value);
  lua_createtable(L, static_cast<int>(infeasibility.blocked.size()), 0);
  for (std::size_t i = 0; i < infeasibility.blocked.size(); ++i) {
    push_record(L,
                {{"lo", infeasibility.blocked[i].first}, {"hi", infeasibility.blocked[i].second}});
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setfield(L, -2, "blocked");
}

void open_deadbeat(lua_State* L, int hop) {
  static const ClassSpec planner_class{
      kDeadbeatClass,
      "dead-beat planner: before each touchdown, the alpha (or k) that brings the next apex to "
      "its target; give it to m:trajectory or sim:run as planner="};
  define_class<DeadbeatPlanner>(
      L, planner_class, "deadbeat",
      {{"plan", protected_function<deadbeat_plan>, &plan_spec()},
       {"crossing", protected_function<deadbeat_crossing>, &crossing_spec()}},
      protected_function<deadbeat_tostring>);
  set_function(L, hop, "deadbeat", protected_function<deadbeat_new>, deadbeat_spec());
}

}  // namespace hoplab::lua
