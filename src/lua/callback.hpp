#pragma once
// A Lua function that C++ calls back (a terrain h(x), an alpha law): kept referenced in the
// registry, and called in protected mode through calling_state() (binding.hpp), the state of
// the hoplab function now running on this thread, so a function made inside a coroutine that
// is gone by the time it is called never touches freed memory. Its Lua errors become
// std::runtime_error, an interrupt (Ctrl-C) becomes hoplab::Interrupted, so the C++ computation
// that called it unwinds as from any C++ failure (keeping what it had computed). It cannot run
// on a thread that runs no Lua (a sweep worker): that is a std::logic_error, and such
// computations use one thread when a callback is involved (Terrain::thread_safe()).
#include <lua.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace hoplab::lua {

class LuaCallback {
 public:
  // References the function at `index`.
  LuaCallback(lua_State* L, int index);
  ~LuaCallback();
  LuaCallback(const LuaCallback&) = delete;
  LuaCallback& operator=(const LuaCallback&) = delete;

  // The function's identity (value_identity.hpp): its code, the values it closes over and the
  // globals it reads, as they are now. On the thread that runs Lua only.
  nlohmann::json identity() const;

  // Calls the function with the `nargs` arguments that `push_args(L)` pushes and returns its
  // one result as a number. A result that is not a number is an InputError naming
  // `parameter`, the rule `rule` and the value (with `where`, e.g. "at x = 3").
  template <typename PushArgs>
  double call_number(const PushArgs& push_args, const std::string& parameter,
                     const std::string& rule, const std::string& where) const {
    lua_State* L = prepare();
    const int nargs = push_args(L);
    return finish(L, nargs, parameter, rule, where);
  }

 private:
  lua_State* prepare() const;  // the calling state, with the function pushed
  double finish(lua_State* L, int nargs, const std::string& parameter, const std::string& rule,
                const std::string& where) const;

  lua_State* main_;  // the main thread, for the registry reference
  int ref_;
};

}  // namespace hoplab::lua
