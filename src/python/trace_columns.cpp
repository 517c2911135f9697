#include "trace_columns.hpp"

#include <pybind11/numpy.h>

#include "hoplab/core/trace.hpp"
#include "hoplab/lua/binding.hpp"

namespace hoplab::python {
namespace {

// The Trace behind `object`, or a TypeError.
Trace& trace_of(lua_State* L, const LuaObject& object) {
  lua_rawgeti(L, LUA_REGISTRYINDEX, object.ref());
  Trace* trace = lua::test_object<Trace>(L, -1);
  lua_pop(L, 1);
  if (!trace)
    throw py::type_error("hoplab: a hop.Trace was expected, got a " + object.class_name());
  return *trace;
}

}  // namespace

py::list trace_columns(const py::object& object) {
  const LuaObject& lua_object = object.cast<const LuaObject&>();
  return lua_object.session()->read([&](lua_State* L) {
    Trace& trace = trace_of(L, lua_object);
    py::list columns;
    for (std::size_t c = 0; c < trace.column_count(); ++c) {
      const std::vector<double>& column = trace.column(c);
      // The Trace hands out const columns; the array may write into them (the data is the
      // trace's to change, as tr:push changes it), never resize them.
      py::array_t<double> array(static_cast<py::ssize_t>(column.size()),
                                const_cast<double*>(column.data()), object);
      columns.append(py::make_tuple(trace.names()[c], trace.units()[c], array));
    }
    return columns;
  });
}

std::string trace_metadata(const LuaObject& object) {
  return object.session()->read(
      [&](lua_State* L) { return trace_of(L, object).metadata().dump(); });
}

}  // namespace hoplab::python
