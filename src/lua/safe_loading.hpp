#pragma once
// hoplab runs Lua source only: precompiled (binary) chunks can crash the interpreter when they
// are corrupt (Lua does not verify bytecode), so load, loadfile, dofile and require refuse
// them, and require finds Lua modules on package.path only (no C modules).
#include <lua.hpp>

namespace hoplab::lua {

// Replaces load, loadfile and dofile with text-only versions and package.searchers with
// package.preload and a text-only Lua searcher.
void restrict_chunk_loading(lua_State* L);

}  // namespace hoplab::lua
