#pragma once
// The Lua binding framework: C++ objects as userdata (a pointer in the userdata, since Lua
// userdata is only 8-byte aligned and Eigen members need more), classes with metatables
// (__index method table, __gc, __tostring, __name), functions wrapped so that every C++
// exception becomes a Lua error carrying the caller's position, and a doc registry for help()
// and tab completion.
#include <lua.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hoplab::lua {

// A documented function or method: `signature` like "hop.slip{m=, k=, l0=, g=} -> slip",
// `summary` one line.
struct FunctionDoc {
  std::string signature;
  std::string summary;
};

struct Method {
  const char* name;
  lua_CFunction function;
  FunctionDoc doc;
};

// Runs `body`, turning a C++ exception into a Lua error "FILE:LINE: NAME: what()" positioned at
// the Lua caller, NAME being the name the function was registered under (the function the user
// called, e.g. "hop.slip" or "slip:step"). Lua's own errors pass through untouched. Every C
// function hoplab registers is wrapped this way (see HOPLAB_LUA_FUNCTION).
int call_protected(lua_State* L, int (*body)(lua_State*));

template <int (*Body)(lua_State*)>
int protected_function(lua_State* L) {
  return call_protected(L, Body);
}

// Registers `function` as field `name` of the table at `table_index`, with its doc; its errors
// carry the name the doc's signature starts with ("hop.slip{...}" -> "hop.slip").
void set_function(lua_State* L, int table_index, const char* name, lua_CFunction function,
                  FunctionDoc doc);

namespace detail {
void define_class(lua_State* L, const char* class_name, const char* prefix,
                  const FunctionDoc& class_doc, const std::vector<Method>& methods,
                  lua_CFunction to_string, lua_CFunction gc);
template <typename T>
struct Box {
  T* object;
};
template <typename T>
int delete_boxed(lua_State* L) {
  auto* box = static_cast<Box<T>*>(lua_touserdata(L, 1));
  delete box->object;
  box->object = nullptr;
  return 0;
}
[[noreturn]] void type_error(lua_State* L, int index, const char* parameter, const char* expected);
}  // namespace detail

// Defines the class of T: a metatable named `class_name` (the __name Lua shows, e.g.
// "hop.Trace") with the methods in its __index table (their errors name "PREFIX:method", e.g.
// "trace:push"), __gc deleting the C++ object and
// __tostring from `to_string`. Methods whose name starts "__" (e.g. __len) become metamethods.
template <typename T>
void define_class(lua_State* L, const char* class_name, const char* prefix,
                  const FunctionDoc& class_doc, const std::vector<Method>& methods,
                  lua_CFunction to_string) {
  detail::define_class(L, class_name, prefix, class_doc, methods, to_string,
                       &detail::delete_boxed<T>);
}

// The doc of a function value or class (help()); empty when none is registered.
FunctionDoc find_function_doc(lua_State* L, int index);
// Methods (name, doc) of the class of the userdata at `index`, in registration order.
std::vector<std::pair<std::string, FunctionDoc>> class_methods(lua_State* L, int index);
// The doc of the class of the userdata at `index`.
FunctionDoc class_doc(lua_State* L, int index);

// Pushes a new object of a class made with define_class; Lua owns it from here.
template <typename T>
T& push_object(lua_State* L, std::unique_ptr<T> object, const char* class_name) {
  auto* box = static_cast<detail::Box<T>*>(lua_newuserdatauv(L, sizeof(detail::Box<T>), 1));
  box->object = nullptr;
  luaL_setmetatable(L, class_name);
  box->object = object.release();
  return *box->object;
}

// The object at `index`, or a Lua error "function: parameter must be a CLASS, got TYPE".
template <typename T>
T& check_object(lua_State* L, int index, const char* class_name, const char* parameter = "self") {
  auto* box = static_cast<detail::Box<T>*>(luaL_testudata(L, index, class_name));
  if (!box || !box->object) detail::type_error(L, index, parameter, class_name);
  return *box->object;
}

template <typename T>
T* test_object(lua_State* L, int index, const char* class_name) {
  auto* box = static_cast<detail::Box<T>*>(luaL_testudata(L, index, class_name));
  return box ? box->object : nullptr;
}

}  // namespace hoplab::lua
