#pragma once
// hoplab run --sandbox: a script that reaches the system through hoplab's writers only. Without
// it a script is code with the rights of its user, as a Python script is (README "Trust"); the
// batch summary counts the files hoplab's own writers made, not what os or io did.
#include <lua.hpp>

namespace hoplab::lua {

// Removes os.execute, os.remove, os.rename, os.tmpname, os.exit, io.open, io.popen, io.lines,
// io.input, io.output, package.loadlib, loadfile, dofile and the debug library (which reaches
// every upvalue and metatable); a call of one is "attempt to call a nil value (field 'execute')".
void remove_system_access(lua_State* L);

}  // namespace hoplab::lua
