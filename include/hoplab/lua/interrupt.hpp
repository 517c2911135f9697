#pragma once
// The interrupt error (Ctrl-C) as a host of the Lua runtime other than Runtime sees it (the Python
// module); src/lua/interrupt_hook.hpp has the hook and the SIGINT scope that raise it.
#include <lua.hpp>

namespace hoplab::lua {

// True when the value at `index` is an interrupt error.
bool is_interrupt_error(lua_State* L, int index);

}  // namespace hoplab::lua
