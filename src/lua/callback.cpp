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

// A callback that calls hoplab, whose callback calls hoplab again, ... nests one prefix per level
// ("f: terrain function failed at x = ...: " 200 times before Lua's C stack overflows). The inner
// message is cut in its middle beyond kMaxInnerMessage characters, so the outermost call and the
// innermost cause both stay readable.
constexpr std::size_t kMaxInnerMessage = 1200;
constexpr std::size_t kKeptEnd = 500;

std::string bounded(const std::string& message) {
  if (message.size() <= kMaxInnerMessage) return message;
  const std::size_t omitted = message.size() - 2 * kKeptEnd;
  return message.substr(0, kKeptEnd) + " [... " + std::to_string(omitted) +
         " characters of nested errors ...] " + message.substr(message.size() - kKeptEnd);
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
  if (lua_pcall(L, nargs, 1, 0) != LUA_OK) {
    if (is_interrupt_error(L, -1)) {
      lua_pop(L, 1);
      throw Interrupted();
    }
    std::string message =
        lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : describe_value(L, -1);
    lua_pop(L, 1);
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
