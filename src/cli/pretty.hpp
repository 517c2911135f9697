#pragma once
// Readable text of a Lua value for the REPL: tables as {1, 2, k = v} (nested, sorted keys,
// cycles shown as <cycle>), objects by their __tostring.
#include <lua.hpp>
#include <string>

namespace hoplab::lua {

std::string pretty(lua_State* L, int index);

}  // namespace hoplab::lua
