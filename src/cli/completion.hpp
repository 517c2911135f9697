#pragma once
// Tab completion for the REPL: globals and keywords, fields after "a.b.", methods after "obj:".
#include <lua.hpp>
#include <string>
#include <vector>

namespace hoplab::lua {

// Every completion of `word` (e.g. "hop.tr" -> "hop.trace", "tr:co" -> "tr:column",
// "tr:columns"), sorted and without duplicates.
std::vector<std::string> completions(lua_State* L, const std::string& word);
// The same in protected mode: none when looking them up raises (an __index that errors, a
// pending Ctrl-C), so Tab never takes the REPL down.
std::vector<std::string> protected_completions(lua_State* L, const std::string& word);

}  // namespace hoplab::lua
