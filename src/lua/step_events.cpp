#include "hoplab/lua/step_events.hpp"

#include <cstring>

#include "hoplab/lua/values.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kStoreKey = "hoplab.step_events";  // registry: result -> StepEvents

struct StepEvents {
  EventState touchdown, liftoff;
};

void push_event(lua_State* L, const EventState& e) {
  push_record(L, {{"t", e.t},
                  {"x", e.x},
                  {"y", e.y},
                  {"vx", e.vx},
                  {"vy", e.vy},
                  {"foot_x", e.foot_x},
                  {"foot_y", e.foot_y}});
}

// The store (weak keys: a result that is collected takes its events with it).
void push_store(lua_State* L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, kStoreKey) == LUA_TTABLE) return;
  lua_pop(L, 1);
  lua_newtable(L);
  lua_createtable(L, 0, 1);
  lua_pushliteral(L, "k");
  lua_setfield(L, -2, "__mode");
  lua_setmetatable(L, -2);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, kStoreKey);
}

// The events of the table at `index`, or nullptr.
const StepEvents* events_of(lua_State* L, int index) {
  index = lua_absindex(L, index);
  push_store(L);
  lua_pushvalue(L, index);
  lua_rawget(L, -2);
  const auto* events = static_cast<const StepEvents*>(lua_touserdata(L, -1));
  lua_pop(L, 2);
  return events;
}

// Sets t.touchdown and t.liftoff (raw) from the store, unless already there.
void build_fields(lua_State* L, int index) {
  index = lua_absindex(L, index);
  const StepEvents* events = events_of(L, index);
  if (!events) return;
  for (const char* name : {"touchdown", "liftoff"}) {
    lua_pushstring(L, name);
    if (lua_rawget(L, index) != LUA_TNIL) {
      lua_pop(L, 1);
      continue;
    }
    lua_pop(L, 1);
    lua_pushstring(L, name);
    push_event(L, std::strcmp(name, "touchdown") == 0 ? events->touchdown : events->liftoff);
    lua_rawset(L, index);
  }
}

int result_index(lua_State* L) {
  const char* key = lua_tostring(L, 2);
  if (lua_type(L, 2) != LUA_TSTRING ||
      (std::strcmp(key, "touchdown") != 0 && std::strcmp(key, "liftoff") != 0))
    return 0;
  build_fields(L, 1);
  lua_pushvalue(L, 2);
  lua_rawget(L, 1);
  return 1;
}

// next(t, k), raw: the iterator of __pairs (a script's own `next` is not consulted).
int raw_next(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 2);
  if (lua_next(L, 1)) return 2;
  lua_pushnil(L);
  return 1;
}

int result_pairs(lua_State* L) {
  build_fields(L, 1);
  lua_pushcfunction(L, raw_next);
  lua_pushvalue(L, 1);
  lua_pushnil(L);
  return 3;
}

// The results' metatable, registered as kStepResultClass (its __name).
void push_metatable(lua_State* L) {
  if (luaL_newmetatable(L, kStepResultClass) == 0) return;
  lua_pushcfunction(L, result_index);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, result_pairs);
  lua_setfield(L, -2, "__pairs");
}

}  // namespace

void attach_step_events(lua_State* L, const EventState& touchdown, const EventState& liftoff) {
  const int result = lua_gettop(L);
  push_store(L);
  lua_pushvalue(L, result);
  auto* events = static_cast<StepEvents*>(lua_newuserdatauv(L, sizeof(StepEvents), 0));
  events->touchdown = touchdown;
  events->liftoff = liftoff;
  lua_rawset(L, -3);
  lua_pop(L, 1);
  push_metatable(L);
  lua_setmetatable(L, result);
}

void complete_step_events(lua_State* L, int index) {
  if (!lua_istable(L, index) || !lua_getmetatable(L, index)) return;
  luaL_getmetatable(L, kStepResultClass);
  const bool is_result = lua_rawequal(L, -1, -2);
  lua_pop(L, 2);
  if (is_result) build_fields(L, index);
}

}  // namespace hoplab::lua
