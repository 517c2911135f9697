#pragma once
// The Lua binding framework: C++ objects as userdata, classes with locked metatables (__index
// method table, __gc, __tostring, __name, __metatable), functions wrapped so that every C++
// exception becomes a Lua error that names the function the user called, and the registry of
// specs (spec.hpp) behind help() and tab completion.
//
// An object is a Box in a userdata: a pointer to the C++ object (Lua userdata is only 8-byte
// aligned and Eigen members need more) and a tag naming its C++ type. Objects are recognised
// by that tag, never by a metatable field a script could set, so no userdata (io.stdout, or one
// given another class's metatable through the debug library) is ever read as the wrong type.
#include <lua.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/lua/spec.hpp"

namespace hoplab::lua {

struct Method {
  const char* name;  // "step"; a name starting "__" becomes a metamethod (e.g. "__len")
  lua_CFunction function;
  const FunctionSpec* spec;
};

// Runs `body`, turning a C++ exception into a Lua error "FILE:LINE: NAME: what()" positioned at
// the Lua caller, NAME being the name the function was registered under (the function the user
// called, e.g. "hop.slip" or "slip:step"). hoplab::Interrupted becomes the interrupt error
// (interrupt_hook.hpp). Lua's own errors pass through untouched. While `body` runs,
// calling_state() is L.
int call_protected(lua_State* L, int (*body)(lua_State*));

template <int (*Body)(lua_State*)>
int protected_function(lua_State* L) {
  return call_protected(L, Body);
}

// The name the running hoplab function was registered under ("slip:trajectory"); only inside
// its body.
std::string current_function_name(lua_State* L);

// The Lua state of the innermost hoplab function running on this thread (the coroutine it was
// called from, if any); nullptr on a thread that runs no Lua (a sweep worker). Lua callbacks
// (terrain functions, alpha laws) call back through it.
lua_State* calling_state();

// Registers `function` as field `key` of the table at `table_index`, documented by `spec`; its
// errors name spec.name ("hop.terrain.steps").
void set_function(lua_State* L, int table_index, const char* key, lua_CFunction function,
                  const FunctionSpec& spec);

namespace detail {
template <typename T>
struct Box {
  const void* tag;  // type_tag<T>()
  T* object;
};
template <typename T>
const void* type_tag() {
  static const char tag = 0;
  return &tag;
}
// The Box<T> of the userdata at `index`, or nullptr when it is not one.
template <typename T>
Box<T>* box_at(lua_State* L, int index) {
  if (lua_type(L, index) != LUA_TUSERDATA || lua_rawlen(L, index) != sizeof(Box<T>)) return nullptr;
  auto* box = static_cast<Box<T>*>(lua_touserdata(L, index));
  return box->tag == type_tag<T>() ? box : nullptr;
}
template <typename T>
int delete_boxed(lua_State* L) {
  if (auto* box = box_at<T>(L, 1)) {
    delete box->object;
    box->object = nullptr;
  }
  return 0;
}
void define_class(lua_State* L, const ClassSpec& spec, const char* prefix,
                  const std::vector<Method>& methods, lua_CFunction to_string, lua_CFunction gc);
[[noreturn]] void type_error(lua_State* L, int index, const std::string& parameter,
                             const std::string& expected);
}  // namespace detail

// Defines a class of T objects: a metatable registered as spec.name (the __name Lua shows,
// e.g. "hop.Trace") with the methods in its __index table (their errors name
// "PREFIX:method", e.g. "trace:push"), __gc deleting the C++ object, __tostring from
// `to_string`, and __metatable locking it against getmetatable/setmetatable. Several classes
// may share T (the model classes share StepModel).
template <typename T>
void define_class(lua_State* L, const ClassSpec& spec, const char* prefix,
                  const std::vector<Method>& methods, lua_CFunction to_string) {
  detail::define_class(L, spec, prefix, methods, to_string, &detail::delete_boxed<T>);
}

// A registered function's user-facing name and spec, from the function value at `index`
// (spec is nullptr for values that are not registered hoplab functions).
struct Registered {
  std::string name;
  const FunctionSpec* spec = nullptr;
};
Registered find_registered(lua_State* L, int index);
// The class of the userdata at `index` (nullptr for other values), and its methods in
// registration order.
const ClassSpec* find_class(lua_State* L, int index);
// `index` may also be a class's metatable (push_class_metatable).
std::vector<Registered> class_methods(lua_State* L, int index);
// Every class defined in L, by name, with its methods; every registered function (hop.slip,
// s:step, ...), by name: for the generated API reference (api_reference.hpp), help("s:step")
// and suggestions.
struct RegisteredClass {
  const ClassSpec* spec = nullptr;
  std::vector<Registered> methods;
};
std::vector<RegisteredClass> registered_classes(lua_State* L);
std::vector<Registered> registered_functions(lua_State* L);
// Pushes the metatable of the class named `class_name` ("hop.Slip") and returns true, or pushes
// nothing and returns false; metatable_class gives its ClassSpec.
bool push_class_metatable(lua_State* L, const std::string& class_name);
const ClassSpec* metatable_class(lua_State* L, int meta);

// Pushes a new object of class `class_name` (made with define_class), with `user_values` Lua
// values attached (lua_setiuservalue); Lua owns it from here.
template <typename T>
T& push_object(lua_State* L, std::unique_ptr<T> object, const char* class_name,
               int user_values = 0) {
  auto* box =
      static_cast<detail::Box<T>*>(lua_newuserdatauv(L, sizeof(detail::Box<T>), user_values));
  box->tag = detail::type_tag<T>();
  box->object = nullptr;
  luaL_setmetatable(L, class_name);
  box->object = object.release();
  return *box->object;
}

// The live T object at `index`, or nullptr.
template <typename T>
T* test_object(lua_State* L, int index) {
  auto* box = detail::box_at<T>(L, index);
  return box ? box->object : nullptr;
}

// The T object at `index`, or an error "parameter must be a DESCRIPTION, got TYPE".
template <typename T>
T& check_object(lua_State* L, int index, const std::string& description,
                const std::string& parameter = "self") {
  T* object = test_object<T>(L, index);
  if (!object) detail::type_error(L, index, parameter, description);
  return *object;
}

}  // namespace hoplab::lua
