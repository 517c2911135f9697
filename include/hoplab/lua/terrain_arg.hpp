#pragma once
// Terrain arguments: nil (flat ground at 0), a number (flat ground at that height) or a Lua
// function h(x) returning the ground height (m) under x.
#include <lua.hpp>
#include <memory>

#include "hoplab/core/terrain.hpp"

namespace hoplab::lua {

std::unique_ptr<Terrain> read_terrain(lua_State* L, int index, const char* function);

}  // namespace hoplab::lua
