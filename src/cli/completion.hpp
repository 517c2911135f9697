#pragma once
// Tab completion for the REPL: globals and keywords, fields after "a.b.", methods after "obj:",
// and the option keys of a hoplab call whose table is open ("hop.slip{k" -> "k = ").
#include <lua.hpp>
#include <string>
#include <vector>

namespace hoplab::lua {

// Every completion of `word` (e.g. "hop.tr" -> "hop.trace", "tr:co" -> "tr:column",
// "tr:columns"), sorted and without duplicates.
std::vector<std::string> completions(lua_State* L, const std::string& word);
// With the line's text before the word: inside a call's table ("s:step{y = 0.5, " before "v"),
// the call's option keys that start with the word ("vx = "), then the completions of the word.
std::vector<std::string> completions(lua_State* L, const std::string& word,
                                     const std::string& before);
// The same in protected mode: none when looking them up raises (an __index that errors, a
// pending Ctrl-C), so Tab never takes the REPL down.
std::vector<std::string> protected_completions(lua_State* L, const std::string& word,
                                               const std::string& before = "");

}  // namespace hoplab::lua
