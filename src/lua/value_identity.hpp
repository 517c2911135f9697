#pragma once
// A Lua value as the identity of the study it feeds (engine/cell_engine.hpp: a checkpoint is
// refused when it differs): numbers bit for bit (integers apart from floats), strings, booleans,
// tables by content keyed by their keys' text (and their metatables), hoplab objects by all their
// parameters (models, simulations, legs, terrains, traces, planners, and the values attached to
// them), library tables (math, hop) by name, hoplab and standard library functions by name, and Lua
// functions by their code (function_code.hpp: bytecode without line numbers, so moving a function
// in its file changes nothing), the values they close over, and the globals they read (params, a
// helper function and what it reads in turn). Nesting deeper than a few levels, a C function
// hoplab does not know, a userdata that is no hoplab object and a function that reads globals
// by computed names (_ENV as a value, _G[name]) cannot be compared: they are marked unverified
// (study_identity.hpp), and a journal of such a study resumes only on trust. A value seen before is
// named, not followed.
#include <lua.hpp>
#include <nlohmann/json.hpp>

namespace hoplab::lua {

nlohmann::json value_identity(lua_State* L, int index);

// A hoplab object as the sidecars describe it: {"object": "hop.Deadbeat", "planner": {every
// option}, "model": {...}} (models, simulations, legs, terrains, traces, planners, with all
// their parameters); null for any other value.
nlohmann::json object_description(lua_State* L, int index);

}  // namespace hoplab::lua
