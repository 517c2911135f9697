#pragma once
// Values between Python and Lua. Python to Lua: None, bool, int, float (and numpy scalars),
// str, list/tuple, dict (str or int keys), a 1-D float64 numpy array (a list of numbers),
// hoplab objects of the same session (LuaObject, or a wrapper with `_hoplab_object`), and
// callables (a Lua function that calls back into Python with the GIL). Lua to Python: nil,
// booleans, integers, numbers, strings; a list of numbers with a fraction or more as a float64
// numpy array, other lists as lists, records as dicts; objects and functions as LuaObject.
#include <lua.hpp>
#include <memory>
#include <string>

#include "session.hpp"

namespace hoplab::python {

// Pushes `value`; a value with no Lua form is a TypeError/ValueError naming `where`
// ("hoplab.slip: k"). With the GIL and the session's mutex held, in protected mode.
void push_value(lua_State* L, const std::shared_ptr<Session>& session, const py::handle& value,
                const std::string& where, int depth = 0);

// The value at `index` for Python. Same conditions.
py::object to_python(lua_State* L, const std::shared_ptr<Session>& session, int index,
                     int depth = 0);

}  // namespace hoplab::python
