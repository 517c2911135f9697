// hop.legsim: the articulated leg simulated in ODE under the SLIPic controller (src/sim), and
// hop.knee_torque, the torque-deflection analysis of one stance (Fig. 5).
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/model_binding.hpp"
#include "hoplab/lua/run_commands.hpp"
#include "hoplab/lua/spring_options.hpp"
#include "hoplab/lua/terrain_arg.hpp"
#include "hoplab/lua/values.hpp"
#include "hoplab/sim/knee_torque.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/sim/legsim_step_model.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kLegSimClass = "hop.LegSim";
constexpr const char* kLegSimModelClass = "hop.LegSimModel";

struct LegSimObject {
  explicit LegSimObject(const LegSimParams& params, std::shared_ptr<const Terrain> ground)
      : sim(params), terrain(std::move(ground)) {}
  LegSim sim;
  std::shared_ptr<const Terrain> terrain;  // the default terrain of sim:run
};

LegSimObject& check_sim(lua_State* L, int index) {
  return check_object<LegSimObject>(L, index, kLegSimClass, "self");
}

int legsim_new(lua_State* L) {
  Options options(L, 1, true);
  LegSimParams params;
  if (options.push("leg") != LUA_TNIL) params.leg = check_leg(L, -1, "leg");
  lua_pop(L, 1);
  params.spring = read_spring_law(options);
  params.l0 = options.number("l0", params.l0);
  params.g = options.number("g", params.g);
  params.dt = options.number("dt", params.dt);
  params.mu = options.number("mu", params.mu);
  params.foot_radius = options.number("foot_radius", params.foot_radius);
  params.flight_bandwidth = options.number("flight_bandwidth", params.flight_bandwidth);
  params.trace_dt = options.number("trace_dt", params.trace_dt);
  params.flight_horizon = options.number("flight_horizon", params.flight_horizon);
  params.max_torque = options.number("max_torque");
  auto terrain = read_terrain_option(options);
  options.finish();
  push_object(L, std::make_unique<LegSimObject>(params, std::move(terrain)), kLegSimClass);
  return 1;
}

int legsim_run(lua_State* L) {
  LegSimObject& object = check_sim(L, 1);
  Options options(L, 2);
  Apex start{options.number("x", 0.0), options.required_number("y"), options.required_number("vx")};
  double steps = options.number("steps", 1);
  if (steps != std::floor(steps) || steps < 1 || steps > 1e5)
    throw InputError("steps", "a whole number in [1, 1e5]", format_number(steps));
  std::shared_ptr<const Terrain> terrain = object.terrain;
  if (options.has("terrain")) terrain = read_terrain_option(options);
  RunCommands commands(options, start, *terrain, static_cast<int>(steps));
  options.finish();
  LegSimResult result = object.sim.run(start, commands.law(), static_cast<int>(steps), *terrain);
  push_run_outcome(L, result.ok, result.failure, result.detail, result.hop);
  lua_createtable(L, static_cast<int>(result.hops.size()), 0);
  for (std::size_t i = 0; i < result.hops.size(); ++i) {
    const HopRecord& hop = result.hops[i];
    push_step_result(L, hop.step);
    commands.set_hop_fields(L, i);
    set_number(L, "slipping_steps", hop.slipping_steps);
    set_number(L, "max_friction_ratio", hop.max_friction_ratio);
    lua_pushboolean(L, hop.edge_contact);
    lua_setfield(L, -2, "edge_contact");
    lua_pushboolean(L, hop.early_liftoff);
    lua_setfield(L, -2, "early_liftoff");
    set_number(L, "peak_torque", hop.peak_torque);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setfield(L, -2, "hops");
  set_number(L, "ode_steps", static_cast<double>(result.ode_steps));
  push_trace(L, std::move(result.trace));
  lua_setfield(L, -2, "trace");
  raise_if_interrupted(L, result.failure, result.hop);
  return 1;
}

int legsim_model(lua_State* L) {
  const LegSimObject& sim = check_sim(L, 1);
  push_model(L, std::make_unique<LegSimStepModel>(sim.sim.params(), sim.terrain),
             kLegSimModelClass);
  return 1;
}

int legsim_params(lua_State* L) {
  push_json(L, to_json(check_sim(L, 1).sim.params()));
  return 1;
}

int legsim_tostring(lua_State* L) {
  const LegSimParams& p = check_sim(L, 1).sim.params();
  std::string text = "hop.LegSim(" + std::string(knee_name(p.leg.knee)) +
                     " knee, k=" + format_number(stiffness_at_rest(p.spring, p.l0)) +
                     ", l0=" + format_number(p.l0) + ", dt=" + format_number(p.dt) + ")";
  lua_pushstring(L, text.c_str());
  return 1;
}

int knee_torque(lua_State* L) {
  Options options(L, 1);
  if (options.push("trace") == LUA_TNIL) throw InputError("trace", "given", "nil");
  const Trace& trace = check_trace(L, -1, "trace");
  lua_pop(L, 1);
  double hop = options.number("hop", 1);
  if (hop != std::floor(hop) || hop < 1)
    throw InputError("hop", "a whole number >= 1", format_number(hop));
  options.finish();
  KneeTorqueCurve curve = knee_torque_curve(trace, static_cast<int>(hop));
  push_record(L, {{"rows", static_cast<double>(curve.rows)},
                  {"stored_work", curve.stored_work},
                  {"enclosed_area", curve.enclosed_area},
                  {"hysteresis", curve.hysteresis},
                  {"stiffness", curve.stiffness},
                  {"offset", curve.offset},
                  {"r_squared", curve.r_squared}});
  return 1;
}

}  // namespace

void open_legsim(lua_State* L, int hop) {
  define_class<LegSimObject>(
      L, kLegSimClass, "legsim",
      {"hop.LegSim", "the articulated leg in ODE under the SLIPic operational space controller"},
      {
          {"run",
           protected_function<legsim_run>,
           {"sim:run{y=, vx=, x=0, alpha=number|function(hop, apex), steps=1, terrain=, "
            "planner=, commands=} -> {ok=, failure=, reason=, hops={...}, trace=, ode_steps=}",
            "simulate apex to apex; hops[i] has y, vx, alpha, dl, loss, l0_stance, ..."}},
          {"model",
           protected_function<legsim_model>,
           {"sim:model() -> model",
            "the simulated leg as a hopping model: step, apex_map, fixed_points, "
            "periodic_alpha, basin, ... run in ODE, and a planner model"}},
          {"params",
           protected_function<legsim_params>,
           {"sim:params() -> table", "the simulation's parameters"}},
      },
      protected_function<legsim_tostring>);
  define_model_class(L, kLegSimModelClass, "legsim_model",
                     {"hop.LegSimModel",
                      "the articulated leg in ODE as a hopping model, one "
                      "simulated apex-to-apex run per step"});
  set_function(L, hop, "legsim", protected_function<legsim_new>,
               {"hop.legsim{leg=hop.leg{}, k=4000, l0=0.30, g=9.81, dt=1e-4, mu=1, terrain=0, "
                "spring=, s_seg=, c_rot=, trace_dt=1e-3, flight_bandwidth=40, foot_radius=1e-3, "
                "flight_horizon=10, max_torque=} -> sim",
                "the articulated leg simulated in ODE (paper sec. III.A)"});
  set_function(L, hop, "knee_torque", protected_function<knee_torque>,
               {"hop.knee_torque{trace=, hop=1} -> {stored_work=, enclosed_area=, hysteresis=, "
                "stiffness=, offset=, r_squared=}",
                "knee torque against deflection over one stance of a sim trace (Fig. 5)"});
}

}  // namespace hoplab::lua
