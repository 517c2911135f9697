#pragma once
// The touchdown and liftoff tables of a step result, built when a script first reads them.
// A step result is made for every s:step and every hop of a run, and most callers read only its
// apex: its two nested event tables were a third of the binding's cost per step
// (bench/lua_bench.cpp). The events are kept in a weak-keyed store beside the result; the
// result's shared metatable builds r.touchdown / r.liftoff on first access (__index, then kept
// in the table) and before any traversal (__pairs, and the REPL's printer), so the result reads
// as a plain table with both fields.
#include <lua.hpp>

#include "hoplab/model/step_model.hpp"

namespace hoplab::lua {

// The __name of a step result's metatable, by which help(r) knows it.
inline constexpr const char* kStepResultClass = "hop.Step";

// Gives the table on top of the stack the lazy fields touchdown and liftoff.
void attach_step_events(lua_State* L, const EventState& touchdown, const EventState& liftoff);

// Builds the lazy fields of the table at `index` now (no effect on any other value).
void complete_step_events(lua_State* L, int index);

}  // namespace hoplab::lua
