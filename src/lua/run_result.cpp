#include "run_result.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/step_events.hpp"
#include "hoplab/lua/values.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kRunClass = "hop.Run";
constexpr const char* kStepClass = kStepResultClass;  // help("hop.Step"), help(step)

// t[key] (or t[key][sub]) as a number, NaN when absent; raw, so printing runs no user code.
double number_field(lua_State* L, int table, const char* key, const char* sub = nullptr) {
  if (sub) complete_step_events(L, table);
  lua_pushstring(L, key);
  lua_rawget(L, table);
  if (sub && lua_istable(L, -1)) {
    lua_pushstring(L, sub);
    lua_rawget(L, -2);
    lua_remove(L, -2);
  }
  double value = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : NAN;
  lua_pop(L, 1);
  return value;
}

std::string cell(double value, const char* format) {
  if (std::isnan(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  // A value that rounds to zero prints as 0, not "-0.0000" (a foot a few nm below the ground).
  if (text[0] == '-' && std::strspn(text + 1, "0.") == std::strlen(text + 1)) return text + 1;
  return text;
}

// One summary row of the hop record on top of the stack.
std::string hop_row(lua_State* L, lua_Integer hop) {
  const int record = lua_gettop(L);
  char text[160];
  std::snprintf(text, sizeof text, "%4lld  %10s  %10s  %9s  %8s  %8s  %8s",
                static_cast<long long>(hop),
                cell(number_field(L, record, "touchdown", "foot_x"), "%.4f").c_str(),
                cell(number_field(L, record, "touchdown", "foot_y"), "%.4f").c_str(),
                cell(number_field(L, record, "alpha") * 180 / M_PI, "%.3f").c_str(),
                cell(number_field(L, record, "y"), "%.4f").c_str(),
                cell(number_field(L, record, "vx"), "%.4f").c_str(),
                cell(number_field(L, record, "E"), "%.3f").c_str());
  return text;
}

// __tostring of a run result: its outcome and one row per hop.
int run_tostring(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_pushstring(L, "ok");
  const bool ok = lua_rawget(L, 1) == LUA_TBOOLEAN && lua_toboolean(L, -1);
  lua_pushstring(L, "reason");
  lua_rawget(L, 1);
  std::string text =
      ok ? "hop.Run: ok"
         : "hop.Run: failed: " + std::string(lua_isstring(L, -1) ? lua_tostring(L, -1) : "?");
  lua_pushstring(L, "hops");
  lua_rawget(L, 1);
  const lua_Integer hops = lua_istable(L, -1) ? static_cast<lua_Integer>(lua_rawlen(L, -1)) : 0;
  text += ", " + std::to_string(hops) + (hops == 1 ? " hop" : " hops");
  text += "\n hop  foot_x (m)  foot_y (m)  alpha (deg)  apex y (m)  vx (m/s)     E (J)";
  for (lua_Integer i = 1; i <= hops; ++i) {
    lua_rawgeti(L, -1, i);
    if (lua_istable(L, -1)) text += "\n" + hop_row(L, i);
    lua_pop(L, 1);
  }
  lua_pushstring(L, text.c_str());
  return 1;
}

}  // namespace

void push_step_result(lua_State* L, const StepResult& r, double mass, double gravity) {
  lua_createtable(L, 0, 14);
  set_boolean(L, "ok", r.ok);
  if (!r.ok) {
    set_string(L, "failure", failure_name(r.failure));
    set_string(L, "reason", r.detail);
  }
  if (r.ok) {
    set_number(L, "x", r.apex.x);
    set_number(L, "y", r.apex.y);
    set_number(L, "vx", r.apex.vx);
    set_number(L, "E", mass * gravity * r.apex.y + 0.5 * mass * r.apex.vx * r.apex.vx);
    set_number(L, "stance_time", r.stance_time);
    set_number(L, "flight_time", r.flight_time);
  }
  set_number(L, "dl", r.dl);
  set_number(L, "loss", r.loss);
  set_number(L, "l0_stance", r.l0_stance);
  attach_step_events(L, r.touchdown, r.liftoff);
}

void push_run_result(lua_State* L, const RunOutcome& outcome, std::size_t hop_count,
                     const std::function<void(std::size_t)>& push_hop, Trace trace,
                     std::shared_ptr<const Terrain> terrain) {
  lua_createtable(L, 0, 8);
  set_boolean(L, "ok", outcome.ok);
  if (!outcome.ok) {
    set_string(L, "failure", failure_name(outcome.failure));
    set_string(L, "reason", outcome.reason);
    set_integer(L, "hop", outcome.failed_hop);
  }
  lua_createtable(L, static_cast<int>(hop_count), 0);
  for (std::size_t i = 0; i < hop_count; ++i) {
    push_hop(i);
    set_integer(L, "hop", static_cast<long long>(i) + 1);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setfield(L, -2, "hops");
  push_trace(L, std::move(trace));
  lua_setfield(L, -2, "trace");
  push_terrain(L, std::move(terrain));
  lua_setfield(L, -2, "terrain");
  if (luaL_newmetatable(L, kRunClass)) {
    lua_pushcfunction(L, run_tostring);
    lua_setfield(L, -2, "__tostring");
  }
  lua_setmetatable(L, -2);
}

const std::vector<Field>& step_result_fields() {
  static const std::vector<Field> fields = {
      {"ok", "", "true when the step reached the next apex"},
      {"failure, reason", "",
       "when not ok: the failure's name (fall, no_touchdown, ...) and what happened"},
      {"x, y", "m", "the next apex (CoG position)"},
      {"vx", "m/s", "the next apex's forward speed"},
      {"E", "J", "energy level of the next apex, m g y + m vx^2 / 2"},
      {"stance_time, flight_time", "s", "time in stance, and in both flight phases"},
      {"dl", "m", "rest-length change at touchdown, l0+ - l0- (SLIPic; 0 for SLIP)"},
      {"loss", "J", "CoG kinetic energy lost in the touchdown impact (SLIPic)"},
      {"l0_stance", "m", "the stance rest length l0+"},
      {"touchdown, liftoff", "",
       "{t, x, y, vx, vy, foot_x, foot_y} of the CoG and foot at each event"},
  };
  return fields;
}

const std::vector<Field>& run_result_fields() {
  static const std::vector<Field> fields = {
      {"ok", "", "true when every hop reached its apex"},
      {"failure, reason", "", "when not ok: the failure's name and what happened"},
      {"hop", "", "when not ok: the index of the hop that failed"},
      {"hops", "",
       "one record per hop attempted (step result fields, alpha, dE, k, plan; a hop the planner "
       "found no plan for: infeasible = {constraint=, message=, ...}, docs/PLANNING.md)"},
      {"trace", "", "every row recorded (hop.Trace), also when the run stopped early"},
      {"terrain", "", "the ground it ran on (hop.Terrain)"},
  };
  return fields;
}

const std::vector<Field>* result_fields(const std::string& name) {
  if (name == kRunClass) return &run_result_fields();
  if (name == kStepClass) return &step_result_fields();
  return nullptr;
}

const std::vector<Field>* result_fields(lua_State* L, int index) {
  if (!lua_istable(L, index) || luaL_getmetafield(L, index, "__name") != LUA_TSTRING)
    return nullptr;
  const std::string name = lua_tostring(L, -1);
  lua_pop(L, 1);
  return result_fields(name);
}

void raise_if_interrupted(lua_State* L, const RunOutcome& outcome) {
  if (outcome.failure != Failure::interrupted) return;
  lua_getglobal(L, "hop");
  if (lua_istable(L, -1)) {
    lua_pushvalue(L, -2);
    lua_setfield(L, -2, "interrupted_run");
  }
  lua_pop(L, 1);
  throw Interrupted("interrupted at hop " + std::to_string(outcome.failed_hop) +
                    "; the hops done and the trace are in hop.interrupted_run");
}

}  // namespace hoplab::lua
