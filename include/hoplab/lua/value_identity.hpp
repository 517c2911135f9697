#pragma once
// A Lua value as the identity of the study it feeds (analysis/cell_engine.hpp: a checkpoint is
// refused when it differs): numbers bit for bit, strings, booleans, tables by content (keys
// sorted), hoplab objects by their parameters (models, simulations, legs, terrains, traces),
// and functions by their code (the bytecode, without line numbers, so moving a function in its
// file changes nothing) and the values they close over. Globals a function reads are not part
// of it. Nesting deeper than a few levels, and a value seen before, are named, not followed.
#include <lua.hpp>
#include <nlohmann/json.hpp>

namespace hoplab::lua {

nlohmann::json value_identity(lua_State* L, int index);

}  // namespace hoplab::lua
