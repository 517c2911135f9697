// The extension module hoplab._hoplab: the sessions (an embedded hoplab Lua runtime each), the
// Lua objects they hand out, the specs of every function and class, and a trace's columns as
// numpy arrays. The Python package (hoplab/__init__.py) makes the user-facing functions and
// classes from the specs at import.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python_errors.hpp"
#include "session.hpp"
#include "sigint.hpp"
#include "specs.hpp"
#include "trace_columns.hpp"

namespace py = pybind11;
using hoplab::python::Callee;
using hoplab::python::LuaObject;
using hoplab::python::Session;

PYBIND11_MODULE(_hoplab, module) {
  module.doc() = "hoplab's C++ core and embedded Lua API (use the package hoplab)";
  hoplab::python::define_errors(module);
  hoplab::python::install_sigint_forwarder();

  py::class_<Session, std::shared_ptr<Session>>(module, "Session")
      .def(py::init<>())
      .def("function_specs", &hoplab::python::function_specs)
      .def("class_specs", &hoplab::python::class_specs)
      .def(
          "call",
          [](Session& session, const std::string& path, const py::tuple& args,
             const py::object& options, const std::string& python_name) {
            return session.call(Callee{path, nullptr, ""}, args, options, python_name);
          },
          py::arg("path"), py::arg("args"), py::arg("options"), py::arg("python_name"),
          "Calls the Lua function at `path` (\"hop.slip\") with `args` and the options dict.");

  py::class_<LuaObject, std::shared_ptr<LuaObject>>(module, "LuaObject")
      .def_property_readonly("class_name", &LuaObject::class_name)
      .def_property_readonly("session", &LuaObject::session)
      .def(
          "call",
          [](const LuaObject& object, const std::string& method, const py::tuple& args,
             const py::object& options, const std::string& python_name) {
            return object.session()->call(Callee{"", &object, method}, args, options, python_name);
          },
          py::arg("method"), py::arg("args"), py::arg("options"), py::arg("python_name"),
          "Calls the object's method (or the object, a Lua function, when method is \"\").")
      .def("trace_columns", &hoplab::python::trace_columns)
      .def("trace_metadata", &hoplab::python::trace_metadata);
}
