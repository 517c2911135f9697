#include "python_errors.hpp"

namespace hoplab::python {
namespace {
PyObject* lua_error_type = nullptr;
PyObject* interrupted_type = nullptr;
}  // namespace

void define_errors(py::module_& module) {
  lua_error_type = PyErr_NewException("hoplab._hoplab.LuaError", PyExc_Exception, nullptr);
  interrupted_type =
      PyErr_NewException("hoplab._hoplab.Interrupted", PyExc_KeyboardInterrupt, nullptr);
  module.attr("LuaError") = py::handle(lua_error_type);
  module.attr("Interrupted") = py::handle(interrupted_type);
}

void raise_lua_error(const std::string& message) {
  PyErr_SetString(lua_error_type, message.c_str());
  throw py::error_already_set();
}

void raise_interrupted(const std::string& message, const py::object& study) {
  py::object error = py::reinterpret_steal<py::object>(
      PyObject_CallFunction(interrupted_type, "s", message.c_str()));
  if (!error) throw py::error_already_set();
  error.attr("study") = study;
  PyErr_SetObject(interrupted_type, error.ptr());
  throw py::error_already_set();
}

}  // namespace hoplab::python
