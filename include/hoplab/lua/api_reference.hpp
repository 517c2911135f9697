#pragma once
// The Lua API reference (docs/API.md), generated from the registered functions' specs and the
// classes' method tables: the text help() prints for each, so the document and the tool cannot
// disagree. `hoplab --dump-api` prints it; a test compares it with the committed file.
#include <lua.hpp>
#include <string>

namespace hoplab::lua {

// Markdown: the functions of hop (by name), the classes with their methods, then each method
// (one entry for the methods that share a spec, such as the models' step).
std::string api_reference(lua_State* L);

}  // namespace hoplab::lua
