#pragma once
// Terrain arguments: nil (flat ground at 0), a number (flat ground at that height), a hop.Terrain
// (hop.terrain.steps, ...) or a Lua function h(x) returning the ground height (m) under x.
#include <lua.hpp>
#include <memory>

#include "hoplab/core/terrain.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/spec.hpp"

namespace hoplab::lua {

std::shared_ptr<const Terrain> read_terrain(lua_State* L, int index);
// The `terrain` option of a call; absent: the value at `fallback_index` (a model's or a
// simulation's own terrain, kept in its object) when given, else flat ground at 0.
std::shared_ptr<const Terrain> read_terrain_option(Options& options, int fallback_index = 0);
// The documentation of a `terrain` option: `fallback` is its default ("0", "the model's").
Param terrain_param(const std::string& fallback, const std::string& doc);

// The hop.Terrain class holds a shared_ptr so models and simulations can keep it.
inline constexpr const char* kTerrainClass = "hop.Terrain";
void push_terrain(lua_State* L, std::shared_ptr<const Terrain> terrain);

}  // namespace hoplab::lua
