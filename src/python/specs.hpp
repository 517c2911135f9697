#pragma once
// The Lua API's specs (lua/spec.hpp) and classes as Python data, from which the Python layer
// (hoplab/_generate.py) makes its functions, classes, signatures and docstrings.
#include <pybind11/pybind11.h>

#include "session.hpp"

namespace hoplab::python {

// [{name, summary, shape, returns, params: [{name, type, unit, default, required, doc, rule,
//   choices, type_text, count, fields}], fields: [{name, unit, doc}], columns, example}], one
// per registered function ("hop.slip", "slip:step"), in name order.
py::list function_specs(Session& session);
// [{name: "hop.Slip", summary, methods: ["slip:step", ...]}], in name order.
py::list class_specs(Session& session);

}  // namespace hoplab::python
