// hop.legsim: the articulated leg simulated in ODE under the SLIPic controller (src/sim), and
// hop.knee_torque, the torque-deflection analysis of one stance (Fig. 5).
#include <cmath>

#include "bindings.hpp"
#include "column_docs.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "hoplab/sim/knee_torque.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/sim/legsim_step_model.hpp"
#include "model_binding.hpp"
#include "parameter_options.hpp"
#include "run_commands.hpp"
#include "run_result.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kLegSimClass = "hop.LegSim";
constexpr const char* kLegSimModelClass = "hop.LegSimModel";

// The sim object keeps its default terrain as its Lua user value 1.
LegSim& check_sim(lua_State* L, int index) {
  return check_object<LegSim>(L, index, kLegSimClass, "self");
}

const FunctionSpec& legsim_spec() {
  static const FunctionSpec spec = [] {
    FunctionSpec s{
        "hop.legsim",
        "the articulated leg simulated in ODE under the SLIPic operational space controller "
        "(paper sec. III.A)",
        {
            value("leg", "hop.Leg", "hop.leg{}",
                  "the leg's bodies (masses, lengths, inertias, knee)"),
        },
        CallShape::options,
        "a hop.LegSim simulation (help(hop.legsim{}) lists its methods)",
        nullptr,
        nullptr,
        "sim = hop.legsim{dt = 1e-4}\nrun = sim:run{y = 0.5, vx = 2.5, alpha = hop.deg(18.5), "
        "steps = 3}"};
    for (const Param& p : option_params(parameter_table<LegSimParams>())) s.params.push_back(p);
    s.params.push_back(terrain_param("0", "the default ground of sim:run and sim:model()"));
    return s;
  }();
  return spec;
}

int legsim_new(lua_State* L) {
  Options options(L, 1, legsim_spec(), true);
  LegSimParams params;
  if (options.push("leg") != LUA_TNIL) params.leg = check_leg(L, -1, "leg");
  lua_pop(L, 1);
  read_fields(options, parameter_table<LegSimParams>(), params);
  options.push("terrain");
  read_terrain(L, -1);  // checked now, kept as the default terrain
  options.finish();
  push_object(L, std::make_unique<LegSim>(params), kLegSimClass, 1);
  lua_pushvalue(L, -2);
  lua_setiuservalue(L, -2, 1);
  return 1;
}

const std::vector<Field>& legsim_hop_fields() {
  static const std::vector<Field> fields = [] {
    std::vector<Field> f = run_result_fields();
    f.push_back({"ode_steps", "", "ODE steps taken"});
    f.push_back({"hops[i]", "", "the step result fields, alpha, dE, k, plan, and:"});
    f.push_back({"hops[i].slipping_steps", "", "stance steps in which the foot slid"});
    f.push_back({"hops[i].max_friction_ratio", "",
                 "largest |F_t| / F_n of the stance (judged while F_n >= 5 % of its peak)"});
    f.push_back({"hops[i].impact_friction_ratio", "", "|P_t| / P_n of the touchdown impulse"});
    f.push_back({"hops[i].sliding_impact", "", "the touchdown impulse slid (it left the cone)"});
    f.push_back({"hops[i].edge_contact", "", "the foot touched a step edge or a riser's face"});
    f.push_back({"hops[i].early_liftoff", "", "the ground let go with the leg short of l0+"});
    f.push_back({"hops[i].peak_torque", "N m", "largest joint torque the stance demanded"});
    f.push_back({"hops[i].peak_demand", "N m", "largest joint torque demand of the hop"});
    f.push_back({"hops[i].saturated_steps", "", "steps with a demand beyond its motor"});
    f.push_back({"hops[i].scuffs", "", "times the rising swing foot met the ground"});
    f.push_back({"hops[i].touchdown_alpha", "rad", "the leg's angle at touchdown (actual)"});
    f.push_back({"hops[i].touchdown_length", "m", "the leg's length at touchdown (actual)"});
    f.push_back({"hops[i].alpha_error", "rad", "touchdown_alpha - the commanded alpha"});
    f.push_back({"hops[i].length_error", "m", "touchdown_length - l0"});
    f.push_back({"hops[i].actuator_work", "J", "work of the joint torques over the hop"});
    f.push_back({"hops[i].contact_work", "J", "work of the ground on the foot (impact, sliding)"});
    f.push_back({"hops[i].energy_residual", "J",
                 "change of mechanical energy less both works: the integration error"});
    return f;
  }();
  return fields;
}

const FunctionSpec& run_spec() {
  static const FunctionSpec spec = [] {
    FunctionSpec s{
        "legsim:run",
        "simulate hops apex to apex (the leg starts in its touchdown posture at the apex)",
        {number("x", "m", "0", "start apex position"),
         number("y", "m", Param::kRequired, "start apex height of the CoG"),
         number("vx", "m/s", Param::kRequired, "start apex speed", Rule::nonnegative()),
         integer("steps", "1", "number of hops", Rule::whole(1, 1e6)),
         terrain_param("the simulation's", "the ground")},
        CallShape::options,
        "a run result (also when a hop fails: the hops and rows before it are kept)",
        &legsim_hop_fields(),
        &legsim_trace_columns_doc(),
        "sim = hop.legsim{}\nrun = sim:run{y = 0.5, vx = 2.5, alpha = hop.deg(18.5), steps = 3}\n"
        "print(run)"};
    for (const Param& p : run_command_params()) s.params.push_back(p);
    return s;
  }();
  return spec;
}

// The fields of a physical hop: friction, actuators, swing and energy.
void set_hardware_fields(lua_State* L, const HopRecord& hop, double l0) {
  set_number(L, "impact_friction_ratio", hop.impact_friction_ratio);
  set_boolean(L, "sliding_impact", hop.sliding_impact);
  set_number(L, "peak_demand", hop.peak_demand);
  set_integer(L, "saturated_steps", hop.saturated_steps);
  set_integer(L, "scuffs", hop.scuffs);
  if (hop.touchdown_length > 0) {  // the hop touched down
    set_number(L, "touchdown_alpha", hop.touchdown_alpha);
    set_number(L, "touchdown_length", hop.touchdown_length);
    set_number(L, "alpha_error", hop.touchdown_alpha - hop.command.alpha);
    set_number(L, "length_error", hop.touchdown_length - l0);
  }
  set_number(L, "actuator_work", hop.actuator_work);
  set_number(L, "contact_work", hop.contact_work);
  set_number(L, "energy_residual", hop.energy_residual);
}

int legsim_run(lua_State* L) {
  LegSim& sim = check_sim(L, 1);
  Options options(L, 2, run_spec());
  Apex start{options.number("x"), options.number("y"), options.number("vx")};
  const int steps = options.integer("steps");
  lua_getiuservalue(L, 1, 1);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  RunCommands commands(options, start, *terrain, steps);
  options.finish();
  nlohmann::json call = {{"function", current_function_name(L)}, {"inputs", options.inputs()}};
  LegSimResult result = sim.run(start, commands.law(), steps, *terrain);
  result.trace.metadata()["call"] = std::move(call);
  const double m = sim.params().leg.total_mass(), g = sim.params().g;
  RunOutcome outcome{result.ok, result.failure, result.detail,
                     result.ok ? 0 : static_cast<int>(result.hops.size())};
  push_run_result(
      L, outcome, result.hops.size(),
      [&](std::size_t i) {
        const HopRecord& hop = result.hops[i];
        push_step_result(L, hop.step, m, g);
        commands.set_hop_fields(L, i);
        set_integer(L, "slipping_steps", hop.slipping_steps);
        set_number(L, "max_friction_ratio", hop.max_friction_ratio);
        set_boolean(L, "edge_contact", hop.edge_contact);
        set_boolean(L, "early_liftoff", hop.early_liftoff);
        set_number(L, "peak_torque", hop.peak_torque);
        set_hardware_fields(L, hop, sim.params().l0);
      },
      std::move(result.trace), terrain);
  set_integer(L, "ode_steps", result.ode_steps);
  raise_if_interrupted(L, outcome);
  return 1;
}

const FunctionSpec& model_spec() {
  static const FunctionSpec spec{
      "legsim:model",
      "the simulated leg as a hopping model (its steps run in ODE), with the "
      "simulation's terrain as its default: apex maps, fixed points, basins and planners on the "
      "real leg",
      {choice("map", "continuous", {"continuous", "reset"},
              "continuous: a step starts from the leg's state at the previous apex (a lead-in "
              "hop from the apex when there is none); reset: from the touchdown posture at "
              "rest, the paper's idealisation")},
      CallShape::options,
      "a hop.LegSimModel"};
  return spec;
}

int legsim_model(lua_State* L) {
  const LegSimParams& params = check_sim(L, 1).params();
  LegReturnMap map = LegReturnMap::continuous;
  if (!lua_isnoneornil(L, 2)) {
    Options options(L, 2, model_spec());
    map = options.choice("map") == "reset" ? LegReturnMap::reset : LegReturnMap::continuous;
    options.finish();
  }
  lua_getiuservalue(L, 1, 1);
  push_model(L, std::make_unique<LegSimStepModel>(params, map), kLegSimModelClass, -1);
  return 1;
}

const FunctionSpec& params_spec() {
  static const FunctionSpec spec{"legsim:params",
                                 "the simulation's parameters",
                                 {},
                                 CallShape::positional,
                                 "a table of the parameters"};
  return spec;
}

int legsim_params(lua_State* L) {
  push_json(L, to_json(check_sim(L, 1).params()));
  return 1;
}

int legsim_tostring(lua_State* L) {
  const LegSimParams& p = check_sim(L, 1).params();
  std::string text = "hop.LegSim(" + std::string(knee_name(p.leg.knee)) +
                     " knee, k=" + display_number(stiffness_at_rest(p.spring, p.l0)) +
                     ", l0=" + display_number(p.l0) + ", dt=" + display_number(p.dt) + ")";
  lua_pushstring(L, text.c_str());
  return 1;
}

const std::vector<Field>& knee_torque_fields() {
  static const std::vector<Field> fields = {
      {"rows", "", "stance rows used"},
      {"stored_work", "J", "|integral of tau_knee d(deflection)| along the loading branch"},
      {"enclosed_area", "J", "area between the loading and unloading branches"},
      {"hysteresis", "", "enclosed_area / stored_work"},
      {"stiffness", "N m/rad",
       "c of the fitted line tau_knee = offset - c knee_deflection (positive: the knee torque "
       "resists the deflection, like a spring)"},
      {"offset", "N m", "the line's torque at zero deflection"},
      {"r_squared", "", "coefficient of determination of the line"},
  };
  return fields;
}

const FunctionSpec& knee_torque_spec() {
  static const FunctionSpec spec{
      "hop.knee_torque",
      "knee torque against knee deflection over one stance of a sim trace (paper Fig. 5)",
      {value("trace", "hop.Trace", Param::kRequired, "a sim:run trace"),
       integer("hop", "1", "the hop whose stance is analysed", Rule::whole(1, 1e6))},
      CallShape::options,
      "the curve's work, hysteresis and fitted stiffness",
      &knee_torque_fields(),
      nullptr,
      "run = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = hop.deg(18.5), steps = 2}\n"
      "c = hop.knee_torque{trace = run.trace, hop = 2}\nprint(c.stiffness, c.hysteresis)"};
  return spec;
}

int knee_torque(lua_State* L) {
  Options options(L, 1, knee_torque_spec());
  options.push("trace");
  if (lua_isnil(L, -1)) throw InputError("trace", "given (a sim:run trace)", "nil");
  const Trace& trace = check_trace(L, -1, "trace");
  const int hop = options.integer("hop");
  options.finish();
  KneeTorqueCurve curve = knee_torque_curve(trace, hop);
  lua_createtable(L, 0, 7);
  set_integer(L, "rows", curve.rows);
  set_number(L, "stored_work", curve.stored_work);
  set_number(L, "enclosed_area", curve.enclosed_area);
  set_number(L, "hysteresis", curve.hysteresis);
  set_number(L, "stiffness", -curve.stiffness);
  set_number(L, "offset", curve.offset);
  set_number(L, "r_squared", curve.r_squared);
  return 1;
}

}  // namespace

void open_legsim(lua_State* L, int hop) {
  static const ClassSpec sim_class{
      kLegSimClass, "the articulated leg in ODE under the SLIPic operational space controller"};
  define_class<LegSim>(L, sim_class, "legsim",
                       {{"run", protected_function<legsim_run>, &run_spec()},
                        {"model", protected_function<legsim_model>, &model_spec()},
                        {"params", protected_function<legsim_params>, &params_spec()}},
                       protected_function<legsim_tostring>);
  static const ClassSpec model_class{
      kLegSimModelClass,
      "the articulated leg in ODE as a hopping model: one simulated apex-to-apex run per step"};
  define_model_class(L, model_class, "legsim_model");
  set_function(L, hop, "legsim", protected_function<legsim_new>, legsim_spec());
  set_function(L, hop, "knee_torque", protected_function<knee_torque>, knee_torque_spec());
}

}  // namespace hoplab::lua
