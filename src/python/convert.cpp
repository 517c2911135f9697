#include "convert.hpp"

#include <pybind11/numpy.h>

#include <cmath>

#include "hoplab/lua/binding.hpp"

namespace hoplab::python {
namespace {

constexpr int kMaxDepth = 64;  // nesting beyond this is a cycle (a list that holds itself)
constexpr const char* kPythonFunctionClass = "hoplab.PythonFunction";

// A Python callable held by a Lua userdata (the upvalue of the Lua function calling it).
struct PythonFunctionBox {
  PyObject* function;
};

int release_python_function(lua_State* L) {
  auto* box = static_cast<PythonFunctionBox*>(lua_touserdata(L, 1));
  if (box->function) {
    py::gil_scoped_acquire gil;
    Py_DECREF(box->function);
    box->function = nullptr;
  }
  return 0;
}

// The Lua face of a Python callable: upvalue 1 the box, upvalue 2 the Session. It takes the
// GIL for the call; an exception it raises is kept by the session, and raised again when the
// hoplab call that ran the callback fails (a Lua error carries its text meanwhile).
int call_python_function(lua_State* L) {
  auto* box = static_cast<PythonFunctionBox*>(lua_touserdata(L, lua_upvalueindex(1)));
  auto* session = static_cast<Session*>(lua_touserdata(L, lua_upvalueindex(2)));
  std::string message;
  bool failed = false;
  {
    py::gil_scoped_acquire gil;
    try {
      const int count = lua_gettop(L);
      const auto owner = session->shared_from_this();
      py::tuple args(count);
      for (int i = 1; i <= count; ++i) args[i - 1] = to_python(L, owner, i);
      py::object result = py::reinterpret_borrow<py::object>(box->function)(*args);
      lua_settop(L, 0);
      push_value(L, owner, result, "the result of a Python callback");
    } catch (py::error_already_set& error) {
      failed = true;
      message = error.what();
      session->keep_callback_error(std::move(error));
    } catch (const std::exception& error) {
      failed = true;
      message = error.what();
    }
  }
  if (failed) {
    lua_pushstring(L, ("Python callback raised " + message).c_str());
    return lua_error(L);
  }
  return 1;
}

void push_python_function(lua_State* L, Session& session, const py::handle& function) {
  auto* box = static_cast<PythonFunctionBox*>(lua_newuserdatauv(L, sizeof(PythonFunctionBox), 0));
  box->function = nullptr;
  if (luaL_newmetatable(L, kPythonFunctionClass)) {
    lua_pushcfunction(L, release_python_function);
    lua_setfield(L, -2, "__gc");
  }
  lua_setmetatable(L, -2);
  box->function = function.inc_ref().ptr();
  lua_pushlightuserdata(L, &session);
  lua_pushcclosure(L, call_python_function, 2);
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

void push_array(lua_State* L, const py::array& array, const std::string& where) {
  if (!array.dtype().is(py::dtype::of<double>()))
    throw py::type_error(where + " must be a float64 array (a list of numbers), got a " +
                         std::string(py::str(array.dtype())) +
                         " array (convert it with .astype(float))");
  if (array.ndim() != 1)
    throw py::value_error(where + " must be a 1-D array (a list of numbers), got shape " +
                          std::string(py::str(array.attr("shape"))));
  const auto values = py::array_t<double>(array).unchecked<1>();
  lua_createtable(L, static_cast<int>(values.shape(0)), 0);
  for (py::ssize_t i = 0; i < values.shape(0); ++i) {
    lua_pushnumber(L, values(i));
    lua_rawseti(L, -2, static_cast<lua_Integer>(i) + 1);
  }
}

void push_sequence(lua_State* L, const std::shared_ptr<Session>& session, const py::sequence& list,
                   const std::string& where, int depth) {
  lua_createtable(L, static_cast<int>(py::len(list)), 0);
  lua_Integer index = 0;
  for (const py::handle& item : list) {
    push_value(L, session, item, where + "[" + std::to_string(index) + "]", depth + 1);
    lua_rawseti(L, -2, ++index);
  }
}

void push_dict(lua_State* L, const std::shared_ptr<Session>& session, const py::dict& dict,
               const std::string& where, int depth) {
  lua_createtable(L, 0, static_cast<int>(py::len(dict)));
  for (const auto& [key, item] : dict) {
    std::string name;
    if (PyUnicode_Check(key.ptr())) {
      name = py::str(key);
      lua_pushstring(L, name.c_str());
    } else if (PyLong_Check(key.ptr()) && !PyBool_Check(key.ptr())) {
      name = py::str(key);
      lua_pushinteger(L, key.cast<long long>());
    } else {
      throw py::type_error(where + ": keys must be strings, got a " + type_name(key));
    }
    if (item.is_none()) {  // an option given as None is an option not given
      lua_pop(L, 1);
      continue;
    }
    push_value(L, session, item, depth == 0 ? where + ": " + name : where + "." + name, depth + 1);
    lua_rawset(L, -3);
  }
}

const LuaObject* object_of(const py::handle& value) {
  if (py::isinstance<LuaObject>(value)) return &value.cast<const LuaObject&>();
  if (py::hasattr(value, "_hoplab_object")) {
    py::object inner = value.attr("_hoplab_object");
    if (py::isinstance<LuaObject>(inner)) return &inner.cast<const LuaObject&>();
  }
  return nullptr;
}

}  // namespace

void push_value(lua_State* L, const std::shared_ptr<Session>& session, const py::handle& value,
                const std::string& where, int depth) {
  if (depth > kMaxDepth) throw py::value_error(where + ": nested too deeply (a cycle?)");
  luaL_checkstack(L, 4, "hoplab: nested too deeply");
  PyObject* object = value.ptr();
  if (value.is_none()) {
    lua_pushnil(L);
  } else if (PyBool_Check(object)) {
    lua_pushboolean(L, object == Py_True);
  } else if (PyLong_Check(object)) {
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(object, &overflow);
    if (overflow)
      lua_pushnumber(L, PyLong_AsDouble(object));
    else
      lua_pushinteger(L, integer);
  } else if (PyFloat_Check(object)) {
    lua_pushnumber(L, PyFloat_AS_DOUBLE(object));
  } else if (PyUnicode_Check(object)) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(object, &size);
    if (!text) throw py::error_already_set();
    lua_pushlstring(L, text, static_cast<size_t>(size));
  } else if (py::isinstance<py::array>(value)) {
    push_array(L, py::reinterpret_borrow<py::array>(value), where);
  } else if (PyList_Check(object) || PyTuple_Check(object)) {
    push_sequence(L, session, py::reinterpret_borrow<py::sequence>(value), where, depth);
  } else if (PyDict_Check(object)) {
    push_dict(L, session, py::reinterpret_borrow<py::dict>(value), where, depth);
  } else if (const LuaObject* lua_object = object_of(value)) {
    if (lua_object->session() != session)
      throw py::value_error(where + ": the " + lua_object->class_name() +
                            " belongs to another thread's hoplab session (make it in this thread)");
    lua_rawgeti(L, LUA_REGISTRYINDEX, lua_object->ref());
  } else if (py::hasattr(value, "dtype") && py::hasattr(value, "item")) {  // a numpy scalar
    push_value(L, session, value.attr("item")(), where, depth + 1);
  } else if (PyCallable_Check(object)) {
    push_python_function(L, *session, value);
  } else {
    throw py::type_error(where + ": cannot pass a " + type_name(value) + " to hoplab");
  }
}

namespace {

py::object list_to_python(lua_State* L, const std::shared_ptr<Session>& session, int index,
                          lua_Integer length, int depth) {
  bool numbers = true, fractions = false;
  for (lua_Integer i = 1; i <= length && numbers; ++i) {
    lua_rawgeti(L, index, i);
    numbers = lua_type(L, -1) == LUA_TNUMBER;
    fractions = fractions || (numbers && !lua_isinteger(L, -1));
    lua_pop(L, 1);
  }
  if (numbers && fractions) {
    py::array_t<double> array(static_cast<py::ssize_t>(length));
    auto values = array.mutable_unchecked<1>();
    for (lua_Integer i = 1; i <= length; ++i) {
      lua_rawgeti(L, index, i);
      values(i - 1) = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
    return std::move(array);
  }
  py::list list(static_cast<std::size_t>(length));
  for (lua_Integer i = 1; i <= length; ++i) {
    lua_rawgeti(L, index, i);
    list[static_cast<std::size_t>(i - 1)] = to_python(L, session, -1, depth + 1);
    lua_pop(L, 1);
  }
  return std::move(list);
}

py::object table_to_python(lua_State* L, const std::shared_ptr<Session>& session, int index,
                           int depth) {
  const lua_Integer length = static_cast<lua_Integer>(lua_rawlen(L, index));
  lua_Integer keys = 0;
  bool list = true;
  for (lua_pushnil(L); lua_next(L, index); lua_pop(L, 1)) {
    ++keys;
    list =
        list && lua_isinteger(L, -2) && lua_tointeger(L, -2) >= 1 && lua_tointeger(L, -2) <= length;
  }
  if (list && keys == length) return list_to_python(L, session, index, length, depth);
  py::dict dict;
  for (lua_pushnil(L); lua_next(L, index); lua_pop(L, 1)) {
    py::object key;
    if (lua_type(L, -2) == LUA_TSTRING)
      key = py::str(lua_tostring(L, -2));
    else if (lua_isinteger(L, -2))
      key = py::int_(lua_tointeger(L, -2));
    else
      key = to_python(L, session, -2, depth + 1);
    dict[key] = to_python(L, session, -1, depth + 1);
  }
  return std::move(dict);
}

py::object object_to_python(lua_State* L, const std::shared_ptr<Session>& session, int index) {
  std::string class_name;
  if (const lua::ClassSpec* spec = lua::find_class(L, index))
    class_name = spec->name;
  else
    class_name = luaL_typename(L, index);
  lua_pushvalue(L, index);
  const int ref = luaL_ref(L, LUA_REGISTRYINDEX);
  return py::cast(std::make_shared<LuaObject>(session, ref, std::move(class_name)));
}

}  // namespace

py::object to_python(lua_State* L, const std::shared_ptr<Session>& session, int index, int depth) {
  index = lua_absindex(L, index);
  if (depth > kMaxDepth) throw py::value_error("hoplab: a Lua table nested too deeply (a cycle?)");
  luaL_checkstack(L, 4, "hoplab: nested too deeply");
  switch (lua_type(L, index)) {
    case LUA_TNIL:
    case LUA_TNONE:
      return py::none();
    case LUA_TBOOLEAN:
      return py::bool_(lua_toboolean(L, index) != 0);
    case LUA_TNUMBER:
      if (lua_isinteger(L, index)) return py::int_(lua_tointeger(L, index));
      return py::float_(lua_tonumber(L, index));
    case LUA_TSTRING: {
      size_t length = 0;
      const char* text = lua_tolstring(L, index, &length);
      PyObject* string = PyUnicode_DecodeUTF8(text, static_cast<Py_ssize_t>(length), "replace");
      if (!string) throw py::error_already_set();
      return py::reinterpret_steal<py::object>(string);
    }
    case LUA_TTABLE:
      return table_to_python(L, session, index, depth);
    default:
      return object_to_python(L, session, index);
  }
}

}  // namespace hoplab::python
