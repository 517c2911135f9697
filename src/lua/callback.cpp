#include "callback.hpp"

#include <stdexcept>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "interrupt_hook.hpp"
#include "value_identity.hpp"

namespace hoplab::lua {
namespace {

lua_State* main_thread(lua_State* L) {
  lua_rawgeti(L, LUA_REGISTRYINDEX, LUA_RIDX_MAINTHREAD);
  lua_State* main = lua_tothread(L, -1);
  lua_pop(L, 1);
  return main;
}

// A callback that calls hoplab, whose callback calls hoplab again, ... nests one prefix (and a
// study's suffix) per level, 200 times before Lua's C stack overflows. Past kMaxInnerMessage
// characters the inner message keeps its two ends and, between them, the innermost cause: the
// error that started the chain, recorded on its way out (the deepest callback that failed).
constexpr std::size_t kMaxInnerMessage = 1200;
constexpr std::size_t kKeptEnd = 300;

struct NestedFailure {
  int depth = 0;        // callbacks running on this thread, one inside the other
  int cause_depth = 0;  // the depth at which `cause` failed; 0: none
  std::string cause;
};
thread_local NestedFailure nested;

struct DepthGuard {
  DepthGuard() { ++nested.depth; }
  ~DepthGuard() {
    if (--nested.depth == 0) nested.cause_depth = 0;
  }
};

// An error leaving the callback at `nested.depth`: the cause of a new chain when it is not a
// shallower step of the chain recorded.
void record_failure(const std::string& message) {
  if (nested.cause_depth != 0 && nested.depth < nested.cause_depth) return;
  nested.cause_depth = nested.depth;
  nested.cause = message.size() <= kKeptEnd ? message : message.substr(0, kKeptEnd) + "...";
}

std::string bounded(const std::string& message) {
  if (message.size() <= kMaxInnerMessage) return message;
  const std::size_t omitted = message.size() - 2 * kKeptEnd;
  return message.substr(0, kKeptEnd) + " [... " + std::to_string(omitted) +
         " characters of nested errors, started by: " + nested.cause + " ...] " +
         message.substr(message.size() - kKeptEnd);
}

}  // namespace

LuaCallback::LuaCallback(lua_State* L, int index) : main_(main_thread(L)) {
  lua_pushvalue(L, index);
  ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
}

LuaCallback::~LuaCallback() {
  lua_State* L = calling_state();
  luaL_unref(L ? L : main_, LUA_REGISTRYINDEX, ref_);
}

lua_State* LuaCallback::prepare() const {
  lua_State* L = calling_state();
  if (!L) throw std::logic_error("hoplab: a Lua function cannot be called from a worker thread");
  luaL_checkstack(L, 8, "hoplab callback");
  lua_rawgeti(L, LUA_REGISTRYINDEX, ref_);
  return L;
}

nlohmann::json LuaCallback::identity() const {
  lua_State* L = prepare();
  nlohmann::json out = value_identity(L, -1);
  lua_pop(L, 1);
  return out;
}

double LuaCallback::finish(lua_State* L, int nargs, const std::string& parameter,
                           const std::string& rule, const std::string& where) const {
  DepthGuard guard;
  if (lua_pcall(L, nargs, 1, 0) != LUA_OK) {
    if (is_interrupt_error(L, -1)) {
      lua_pop(L, 1);
      throw Interrupted();
    }
    std::string message =
        lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : describe_value(L, -1);
    lua_pop(L, 1);
    record_failure(message);
    throw std::runtime_error(parameter + " function failed " + where + ": " + bounded(message));
  }
  if (lua_type(L, -1) != LUA_TNUMBER) {
    std::string got = describe_value(L, -1);
    lua_pop(L, 1);
    throw InputError(parameter, rule, got + " " + where);
  }
  double value = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return value;
}

}  // namespace hoplab::lua
