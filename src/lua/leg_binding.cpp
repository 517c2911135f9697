// hop.leg and the Leg class: the analytic articulated leg (src/leg) for scripts.
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "hoplab/leg/operational_space.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/values.hpp"

namespace hoplab::lua {
namespace {

Segment read_segment(lua_State* L, Options& leg_options, const char* name, Segment segment) {
  if (leg_options.push(name) != LUA_TNIL) {
    Options options(L, -1, false, std::string(name) + ".");
    segment.mass = options.number("mass", segment.mass);
    segment.length = options.number("length", segment.length);
    segment.com = options.number("com", segment.com);
    segment.inertia = options.number("inertia", segment.inertia);
    options.finish();
  }
  lua_pop(L, 1);
  return segment;
}

void push_segment(lua_State* L, const Segment& segment) {
  push_record(L, {{"mass", segment.mass},
                  {"length", segment.length},
                  {"com", segment.com},
                  {"inertia", segment.inertia}});
}

Vec4 read_vec4(lua_State* L, int index, const char* parameter) {
  auto values = check_number_list(L, index, parameter, 4);
  return Vec4(values[0], values[1], values[2], values[3]);
}

Vec4 read_vec4_field(Options& options, const char* key) {
  if (options.push(key) == LUA_TNIL) throw InputError(key, "given (a list of 4 numbers)", "nil");
  Vec4 value = read_vec4(options.state(), -1, key);
  lua_pop(options.state(), 1);
  return value;
}

int leg_new(lua_State* L) {
  LegParams params;
  Options options(L, 1, true);
  params.body_mass = options.number("body_mass", params.body_mass);
  params.thigh = read_segment(L, options, "thigh", params.thigh);
  params.shank = read_segment(L, options, "shank", params.shank);
  params.knee = knee_from_name(options.string("knee").value_or(knee_name(params.knee)));
  options.finish();
  validate(params);
  push_leg(L, params);
  return 1;
}

int leg_params(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  lua_createtable(L, 0, 5);
  lua_pushnumber(L, p.body_mass);
  lua_setfield(L, -2, "body_mass");
  push_segment(L, p.thigh);
  lua_setfield(L, -2, "thigh");
  push_segment(L, p.shank);
  lua_setfield(L, -2, "shank");
  lua_pushstring(L, knee_name(p.knee));
  lua_setfield(L, -2, "knee");
  lua_pushnumber(L, p.total_mass());
  lua_setfield(L, -2, "total_mass");
  return 1;
}

int leg_cog(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Vec2 cog = cog_position(p, read_vec4(L, 2, "q"));
  push_record(L, {{"x", cog.x()}, {"y", cog.y()}});
  return 1;
}

int leg_mass_matrix(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  push_matrix(L, mass_matrix(p, read_vec4(L, 2, "q")));
  return 1;
}

int leg_posture(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2);
  double alpha = options.required_number("alpha");
  double l = options.required_number("l");
  Vec2 cog(options.number("x", 0.0), options.number("y", 0.0));
  options.finish();
  Posture posture = posture_at_cog(p, alpha, l, cog);
  lua_createtable(L, 0, 2);
  push_numbers(L, posture.q.data(), 4);
  lua_setfield(L, -2, "q");
  lua_pushnumber(L, posture.inner_knee);
  lua_setfield(L, -2, "inner_knee");
  return 1;
}

int leg_impact_map(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2);
  double alpha = options.required_number("alpha");
  double l = options.required_number("l");
  options.finish();
  push_matrix(L, cog_impact_map(p, alpha, l));
  return 1;
}

int leg_impact_loss(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2);
  double alpha = options.required_number("alpha");
  double l = options.required_number("l");
  double vx = options.required_number("vx");
  double vy = options.required_number("vy");
  options.finish();
  ImpactLoss loss = impact_loss(p, alpha, l, vx, vy);
  push_record(L, {{"dE", loss.dE},
                  {"fraction", loss.fraction},
                  {"vx", loss.v_plus.x()},
                  {"vy", loss.v_plus.y()},
                  {"dissipated", loss.dissipated}});
  return 1;
}

int leg_osc_torque(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2);
  Vec4 q = read_vec4_field(options, "q");
  Vec4 qd = read_vec4_field(options, "qd");
  if (options.push("F") == LUA_TNIL) throw InputError("F", "given (a list {Fx, Fy} in N)", "nil");
  auto force = check_number_list(L, -1, "F", 2);
  lua_pop(L, 1);
  double g = require_positive("g", options.number("g", kStandardGravity));
  options.finish();
  Vec2 tau = slip_control_torque(p, q, qd, Vec2(force[0], force[1]), g);
  push_record(L, {{"tau_hip", tau[0]}, {"tau_knee", tau[1]}});
  return 1;
}

int leg_tostring(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  lua_pushfstring(L, "hop.Leg(%s knee, %f kg, thigh %f m, shank %f m)", knee_name(p.knee),
                  p.total_mass(), p.thigh.length, p.shank.length);
  return 1;
}

}  // namespace

LegParams& push_leg(lua_State* L, const LegParams& params) {
  return push_object(L, std::make_unique<LegParams>(params), kLegClass);
}

const LegParams& check_leg(lua_State* L, int index, const char* parameter) {
  return check_object<LegParams>(L, index, kLegClass, parameter);
}

void open_leg(lua_State* L, int hop) {
  define_class<LegParams>(
      L, kLegClass, "leg",
      {"hop.Leg",
       "planar articulated leg: body (fixed pitch), thigh, shank, point foot; "
       "q = {x_body, y_body, phi_hip, phi_knee}"},
      {
          {"params",
           protected_function<leg_params>,
           {"leg:params() -> {body_mass=, thigh=, shank=, knee=, total_mass=}",
            "every parameter of the leg"}},
          {"cog",
           protected_function<leg_cog>,
           {"leg:cog(q) -> {x=, y=}", "the aggregated centre of gravity at posture q"}},
          {"mass_matrix",
           protected_function<leg_mass_matrix>,
           {"leg:mass_matrix(q) -> 4x4 table", "joint-space mass matrix M(q) (eq. 2)"}},
          {"posture",
           protected_function<leg_posture>,
           {"leg:posture{alpha=, l=, x=0, y=0} -> {q=, inner_knee=}",
            "inverse kinematics: foot at l (sin alpha, -cos alpha) from the CoG at (x, y)"}},
          {"impact_map",
           protected_function<leg_impact_map>,
           {"leg:impact_map{alpha=, l=} -> 2x2 table",
            "C(alpha, l) of eq. 15: CoG velocity after touchdown = C * before"}},
          {"impact_loss",
           protected_function<leg_impact_loss>,
           {"leg:impact_loss{alpha=, l=, vx=, vy=} -> {dE=, fraction=, vx=, vy=, dissipated=}",
            "CoG kinetic energy lost at touchdown (eq. 17) and the CoG velocity after it"}},
          {"osc_torque",
           protected_function<leg_osc_torque>,
           {"leg:osc_torque{q=, qd=, F={Fx, Fy}, g=9.81} -> {tau_hip=, tau_knee=}",
            "SLIP control law (eq. 12): joint torques giving the CoG the SLIP acceleration"}},
      },
      protected_function<leg_tostring>);
  set_function(L, hop, "leg", protected_function<leg_new>,
               {"hop.leg{body_mass=, thigh={mass=, length=, com=, inertia=}, shank={...}, "
                "knee=\"forward\"|\"backward\"} -> leg",
                "the articulated leg (defaults: 5.4 kg, 0.2 m segments, forward knee)"});
}

}  // namespace hoplab::lua
