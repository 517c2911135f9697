#pragma once
// The exceptions the extension raises; the Python layer (hoplab/_errors.py) turns LuaError
// into hoplab.InputError (a ValueError) or hoplab.InputTypeError (also a TypeError) with the
// Python names of the functions.
#include <pybind11/pybind11.h>

#include <string>

namespace hoplab::python {

namespace py = pybind11;

// Creates _hoplab.LuaError (an Exception) and _hoplab.Interrupted (a KeyboardInterrupt) in
// `module`.
void define_errors(py::module_& module);

// A Lua error, its message as Lua has it ("hop.slip: k must be > 0, got -5").
[[noreturn]] void raise_lua_error(const std::string& message);
// A Ctrl-C; `study` (None or the finished cells of an interrupted study) is its .study.
[[noreturn]] void raise_interrupted(const std::string& message, const py::object& study);

}  // namespace hoplab::python
