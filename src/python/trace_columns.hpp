#pragma once
// A hop.Trace's columns as numpy arrays that share the C++ Trace's memory (no copy): each array's
// base is the LuaObject, so the trace lives as long as any of its arrays. The memory moves when
// the trace grows, so the Python layer refuses Trace.push while an array is alive.
#include "session.hpp"

namespace hoplab::python {

// [(name, unit, array)], in column order; `object` must be a hop.Trace.
py::list trace_columns(const py::object& object);
// The trace's metadata (the CSV sidecar's "parameters" and the like) as JSON text.
std::string trace_metadata(const LuaObject& object);

}  // namespace hoplab::python
