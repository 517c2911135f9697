#pragma once
// What a Lua function's code says about the study it computes (value_identity.hpp): a hash of
// its bytecode without the lines it was defined on (lua_dump with strip keeps those), so moving
// a function in its file changes nothing, and the globals it reads (the names its code, and the
// code of the functions it defines, looks up in _ENV). Read from lua_dump's stripped chunk in
// the format of Lua 5.4; a chunk in another format gives the hash of its bytes and no globals.
#include <cstdint>
#include <lua.hpp>
#include <string>
#include <vector>

namespace hoplab::lua {

struct FunctionCode {
  std::string hash;                  // 16 hex digits
  std::vector<std::string> globals;  // the names read from _ENV, sorted, each once
  // False when the chunk could not be read, or the code also uses _ENV as a value (_ENV[name],
  // a function with more than 255 constants), so `globals` may miss some.
  bool globals_complete = false;
};

// The code of the Lua function at `index` (not a C function).
FunctionCode function_code(lua_State* L, int index);

}  // namespace hoplab::lua
