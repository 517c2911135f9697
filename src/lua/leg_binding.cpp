// hop.leg and the Leg class: the analytic articulated leg (src/leg) for scripts.
#include <cmath>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "hoplab/leg/operational_space.hpp"
#include "hoplab/leg/presets.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "parameter_options.hpp"

namespace hoplab::lua {
namespace {

// "the preset's (fig2: 1.2, paper: 0.4)": a field's default under each named leg.
std::string preset_default_of(double fig2, double paper) {
  return "the preset's (fig2: " + display_number(fig2) + ", paper: " + display_number(paper) + ")";
}
std::string preset_default(double (*field)(const LegParams&)) {
  return preset_default_of(field(leg_preset("fig2")), field(leg_preset("paper")));
}

// The options of a segment, each defaulting to the preset's value.
template <Segment LegParams::*segment>
std::vector<Param> segment_fields() {
  return option_params<Segment>(parameter_table<Segment>(), Segment{},
                                [](const ParameterField<Segment>& field) {
                                  return preset_default_of(field.get((leg_preset("fig2").*segment)),
                                                           field.get(leg_preset("paper").*segment));
                                });
}

const std::vector<Param>& thigh_fields() {
  static const std::vector<Param> fields = segment_fields<&LegParams::thigh>();
  return fields;
}

const std::vector<Param>& shank_fields() {
  static const std::vector<Param> fields = segment_fields<&LegParams::shank>();
  return fields;
}

const FunctionSpec& leg_spec() {
  static const FunctionSpec spec{
      "hop.leg",
      "the planar articulated leg: a main body with fixed pitch (hip at its CoM), a thigh, a "
      "shank and a point foot; q = {x_body, y_body, phi_hip, phi_knee}",
      {choice("preset", "fig2", leg_preset_names(),
              "the named leg the other options change: paper (fitted to all of the paper's "
              "read-outs, scripts/fit_leg.lua), fig2 or default (3.6/1.2/0.6 kg on 0.2 m "
              "segments, forward knee, fitted to Fig. 2 alone)"),
       number("body_mass", "kg", preset_default([](const LegParams& p) { return p.body_mass; }),
              "main body mass (motors, gearboxes, springs)", Rule::positive()),
       table("thigh", &thigh_fields(), "see below", "the thigh {mass=, length=, com=, inertia=}"),
       table("shank", &shank_fields(), "see below", "the shank {mass=, length=, com=, inertia=}"),
       choice("knee", "the preset's", {"forward", "backward"},
              "knee direction: forward (Fig. 1c, phi_knee < 0) or backward (Fig. 1b); the "
              "preset's when absent (fig2: forward, paper: " +
                  std::string(knee_name(leg_preset("paper").knee)) + ")")},
      CallShape::options,
      "a hop.Leg (help(hop.leg{}) lists its methods)",
      nullptr,
      nullptr,
      "leg = hop.leg{preset = \"paper\", shank = {mass = 0.3}}\nprint(leg:params().total_mass)"};
  return spec;
}

Segment read_segment(Options& leg_options, const char* name, Segment segment) {
  Options options = leg_options.table(name);
  read_fields(options, parameter_table<Segment>(), segment);
  options.finish();
  return segment;
}

void push_segment(lua_State* L, const Segment& segment) {
  push_fields(L, parameter_table<Segment>(), segment);
}

Vec4 to_vec4(const std::vector<double>& values) {
  return Vec4(values[0], values[1], values[2], values[3]);
}

int leg_new(lua_State* L) {
  Options options(L, 1, leg_spec(), true);
  LegParams params = leg_preset(options.choice("preset"));
  params.body_mass = options.optional_number("body_mass").value_or(params.body_mass);
  params.thigh = read_segment(options, "thigh", params.thigh);
  params.shank = read_segment(options, "shank", params.shank);
  if (options.has("knee")) params.knee = knee_from_name(options.choice("knee"));
  options.finish();
  validate(params);
  push_leg(L, params);
  return 1;
}

const FunctionSpec& params_spec() {
  static const std::vector<Field> fields = {
      {"body_mass", "kg", "main body mass"},
      {"thigh, shank", "", "{mass=, length=, com=, inertia=} of each segment"},
      {"knee", "", "\"forward\" or \"backward\""},
      {"total_mass", "kg", "body + thigh + shank"}};
  static const FunctionSpec spec{
      "leg:params", "every parameter of the leg", {}, CallShape::positional, "a table", &fields};
  return spec;
}

int leg_params(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  lua_createtable(L, 0, 5);
  set_number(L, "body_mass", p.body_mass);
  push_segment(L, p.thigh);
  lua_setfield(L, -2, "thigh");
  push_segment(L, p.shank);
  lua_setfield(L, -2, "shank");
  set_string(L, "knee", knee_name(p.knee));
  set_number(L, "total_mass", p.total_mass());
  return 1;
}

Param q_param() {
  return numbers("q", "m, m, rad, rad", Param::kRequired,
                 "posture {x_body, y_body, phi_hip, "
                 "phi_knee}",
                 Rule::finite(), 4);
}

const FunctionSpec& cog_spec() {
  static const std::vector<Field> fields = {
      {"x, y", "m", "the aggregated CoG of the three bodies"}};
  static const FunctionSpec spec{"leg:cog",   "the centre of gravity at posture q",
                                 {q_param()}, CallShape::positional,
                                 "{x=, y=}",  &fields,
                                 nullptr,     "c = hop.leg{}:cog{0, 0.3, 0.9, -1.1}"};
  return spec;
}

int leg_cog(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Vec2 cog = cog_position(p, to_vec4(Arguments(L, cog_spec(), 2).numbers(2)));
  push_record(L, {{"x", cog.x()}, {"y", cog.y()}});
  return 1;
}

const FunctionSpec& mass_matrix_spec() {
  static const FunctionSpec spec{"leg:mass_matrix",
                                 "the joint-space mass matrix M(q) (eq. 2)",
                                 {q_param()},
                                 CallShape::positional,
                                 "a 4x4 table of rows (kg, kg m, kg m^2)"};
  return spec;
}

int leg_mass_matrix(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  push_matrix(L, mass_matrix(p, to_vec4(Arguments(L, mass_matrix_spec(), 2).numbers(2))));
  return 1;
}

const FunctionSpec& posture_spec() {
  static const std::vector<Field> fields = {
      {"q", "m, m, rad, rad", "{x_body, y_body, phi_hip, phi_knee}"},
      {"inner_knee", "rad", "the paper's inner knee angle, pi - |phi_knee|"}};
  static const FunctionSpec spec{
      "leg:posture",
      "inverse kinematics: the posture with the foot at l (sin alpha, -cos alpha) from the CoG "
      "at (x, y)",
      {number("alpha", "rad", Param::kRequired, "leg angle from the vertical",
              rules::angle_of_attack()),
       number("l", "m", Param::kRequired, "CoG-foot distance", Rule::positive()),
       number("x", "m", "0", "CoG x"), number("y", "m", "0", "CoG y")},
      CallShape::options,
      "{q=, inner_knee=}",
      &fields,
      nullptr,
      "p = hop.leg{}:posture{alpha = hop.deg(17.8), l = 0.3}\nprint(hop.todeg(p.inner_knee))"};
  return spec;
}

int leg_posture(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2, posture_spec());
  double alpha = options.number("alpha");
  double l = options.number("l");
  Vec2 cog(options.number("x"), options.number("y"));
  options.finish();
  Posture posture = posture_at_cog(p, alpha, l, cog);
  lua_createtable(L, 0, 2);
  push_numbers(L, posture.q.data(), 4);
  lua_setfield(L, -2, "q");
  set_number(L, "inner_knee", posture.inner_knee);
  return 1;
}

std::vector<Param> touchdown_params() {
  return {number("alpha", "rad", Param::kRequired, "leg angle from the vertical at touchdown",
                 rules::angle_of_attack()),
          number("l", "m", Param::kRequired, "CoG-foot distance at touchdown", Rule::positive())};
}

const FunctionSpec& impact_map_spec() {
  static const FunctionSpec spec{
      "leg:impact_map",
      "C(alpha, l) of eq. 15: the CoG velocity after touchdown is C times the one before",
      touchdown_params(), CallShape::options, "a 2x2 table of rows"};
  return spec;
}

int leg_impact_map(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2, impact_map_spec());
  double alpha = options.number("alpha");
  double l = options.number("l");
  options.finish();
  push_matrix(L, cog_impact_map(p, alpha, l));
  return 1;
}

const FunctionSpec& impact_loss_spec() {
  static const std::vector<Field> fields = {
      {"dE", "J",
       "CoG kinetic energy lost at touchdown (eq. 17): what SLIPic's pre-compression "
       "puts back"},
      {"fraction", "", "dE over the CoG's kinetic energy before the impact"},
      {"vx, vy", "m/s", "the CoG velocity after the impact"},
      {"dissipated", "J",
       "the part of dE really dissipated (the rest stays in the segments' "
       "motion relative to the CoG)"}};
  static const FunctionSpec spec = [] {
    FunctionSpec s{"leg:impact_loss",
                   "the CoG kinetic energy lost at touchdown (eq. 17) and the CoG velocity after "
                   "it",
                   touchdown_params(),
                   CallShape::options,
                   "{dE=, fraction=, vx=, vy=, dissipated=}",
                   &fields,
                   nullptr,
                   "loss = hop.leg{}:impact_loss{alpha = hop.deg(17.8), l = 0.3, vx = 2.5, "
                   "vy = -2.05}"};
    s.params.push_back(number("vx", "m/s", Param::kRequired, "CoG velocity before the impact",
                              Rule::open(-1e3, 1e3)));
    s.params.push_back(number("vy", "m/s", Param::kRequired, "CoG velocity before the impact",
                              Rule::open(-1e3, 1e3)));
    return s;
  }();
  return spec;
}

int leg_impact_loss(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2, impact_loss_spec());
  double alpha = options.number("alpha");
  double l = options.number("l");
  double vx = options.number("vx");
  double vy = options.number("vy");
  options.finish();
  ImpactLoss loss = impact_loss(p, alpha, l, vx, vy);
  push_record(L, {{"dE", loss.dE},
                  {"fraction", loss.fraction},
                  {"vx", loss.v_plus.x()},
                  {"vy", loss.v_plus.y()},
                  {"dissipated", loss.dissipated}});
  return 1;
}

const FunctionSpec& osc_torque_spec() {
  static const std::vector<Field> fields = {{"tau_hip, tau_knee", "N m", "the joint torques"}};
  static const FunctionSpec spec{
      "leg:osc_torque",
      "the SLIP control law (eq. 12): the joint torques that give the CoG the acceleration of "
      "a point mass under the leg force F",
      {q_param(),
       numbers("qd", "m/s, m/s, rad/s, rad/s", Param::kRequired, "the rates of q", Rule::finite(),
               4),
       numbers("F", "N", Param::kRequired, "leg force on the CoG {Fx, Fy}", Rule::finite(), 2),
       number("g", "m/s^2", "9.81", "gravity", rules::gravity())},
      CallShape::options,
      "{tau_hip=, tau_knee=}",
      &fields};
  return spec;
}

int leg_osc_torque(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  Options options(L, 2, osc_torque_spec());
  Vec4 q = to_vec4(options.numbers("q"));
  Vec4 qd = to_vec4(options.numbers("qd"));
  std::vector<double> force = options.numbers("F");
  double g = options.number("g");
  options.finish();
  Vec2 tau = slip_control_torque(p, q, qd, Vec2(force[0], force[1]), g);
  push_record(L, {{"tau_hip", tau[0]}, {"tau_knee", tau[1]}});
  return 1;
}

int leg_tostring(lua_State* L) {
  const LegParams& p = check_leg(L, 1);
  std::string text = "hop.Leg(" + std::string(knee_name(p.knee)) + " knee, " +
                     display_number(p.total_mass()) + " kg, thigh " +
                     display_number(p.thigh.length) + " m, shank " +
                     display_number(p.shank.length) + " m)";
  lua_pushstring(L, text.c_str());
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
  static const ClassSpec leg_class{
      kLegClass,
      "planar articulated leg: body (fixed pitch), thigh, shank, point foot; q = {x_body, "
      "y_body, phi_hip, phi_knee}"};
  define_class<LegParams>(
      L, leg_class, "leg",
      {{"params", protected_function<leg_params>, &params_spec()},
       {"cog", protected_function<leg_cog>, &cog_spec()},
       {"mass_matrix", protected_function<leg_mass_matrix>, &mass_matrix_spec()},
       {"posture", protected_function<leg_posture>, &posture_spec()},
       {"impact_map", protected_function<leg_impact_map>, &impact_map_spec()},
       {"impact_loss", protected_function<leg_impact_loss>, &impact_loss_spec()},
       {"osc_torque", protected_function<leg_osc_torque>, &osc_torque_spec()}},
      protected_function<leg_tostring>);
  set_function(L, hop, "leg", protected_function<leg_new>, leg_spec());
}

}  // namespace hoplab::lua
