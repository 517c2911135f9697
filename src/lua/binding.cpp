#include "hoplab/lua/binding.hpp"

#include <algorithm>
#include <exception>
#include <new>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/suggestion.hpp"
#include "hoplab/lua/args.hpp"
#include "interrupt_hook.hpp"

namespace hoplab::lua {
namespace {

// Registry table: function value -> {name = qualified name, spec = FunctionSpec*}; weak keys.
constexpr const char* kRegistry = "hoplab.functions";
constexpr const char* kClassField = "__hoplab_class";  // metatable field: the ClassSpec*

thread_local lua_State* current_state = nullptr;

// Sets calling_state() for the duration of a call (restored on every exit).
class CallingState {
 public:
  explicit CallingState(lua_State* L) : previous_(current_state) { current_state = L; }
  ~CallingState() { current_state = previous_; }
  CallingState(const CallingState&) = delete;
  CallingState& operator=(const CallingState&) = delete;

 private:
  lua_State* previous_;
};

void push_registry(lua_State* L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, kRegistry) == LUA_TTABLE) return;
  lua_pop(L, 1);
  lua_newtable(L);
  lua_newtable(L);
  lua_pushstring(L, "k");
  lua_setfield(L, -2, "__mode");
  lua_setmetatable(L, -2);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, kRegistry);
}

// Pushes `function` as a closure whose upvalue is its user-facing name, and records its spec.
void push_named_function(lua_State* L, const std::string& qualified_name, lua_CFunction function,
                         const FunctionSpec* spec) {
  lua_pushstring(L, qualified_name.c_str());
  lua_pushcclosure(L, function, 1);
  push_registry(L);
  lua_pushvalue(L, -2);
  lua_createtable(L, 0, 2);
  lua_pushstring(L, qualified_name.c_str());
  lua_setfield(L, -2, "name");
  lua_pushlightuserdata(L, const_cast<FunctionSpec*>(spec));
  lua_setfield(L, -2, "spec");
  lua_rawset(L, -3);
  lua_pop(L, 1);
}

// The error message of the exception being handled, or nullopt for an interrupt.
std::string exception_message(bool& interrupted) {
  try {
    throw;
  } catch (const Interrupted& interrupt) {
    interrupted = true;
    return interrupt.what();
  } catch (const std::bad_alloc&) {
    return "out of memory";
  } catch (const std::exception& error) {
    return error.what();
  }
}

// The __index of a class's methods table: a name that is no method is an error with the closest
// method ("hop.Slip has no method 'fixed_point'; did you mean 'fixed_points'?"), not a nil that
// fails later as "attempt to call a nil value". Upvalue 1: the class name; 1: the table, 2: key.
int no_such_method(lua_State* L) {
  if (lua_type(L, 2) != LUA_TSTRING) return 0;  // obj[1]: nil, as for any table
  const std::string key = lua_tostring(L, 2);
  std::vector<std::string> names;
  for (lua_pushnil(L); lua_next(L, 1); lua_pop(L, 1))
    if (lua_type(L, -2) == LUA_TSTRING) names.emplace_back(lua_tostring(L, -2));
  const std::string hint = did_you_mean(key, names);
  luaL_where(L, 1);  // the line of the script that named it
  lua_pushfstring(L, "%s has no method or field '%s'%s", lua_tostring(L, lua_upvalueindex(1)),
                  key.c_str(), hint.empty() ? " (help(object) lists its methods)" : hint.c_str());
  lua_concat(L, 2);
  return lua_error(L);
}

// Gives the methods table on top of the stack the no_such_method guard.
void guard_methods(lua_State* L, const std::string& class_name) {
  lua_createtable(L, 0, 1);
  lua_pushstring(L, class_name.c_str());
  lua_pushcclosure(L, no_such_method, 1);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
}

}  // namespace

std::string current_function_name(lua_State* L) {
  const char* name = lua_tostring(L, lua_upvalueindex(1));
  return name ? name : "";
}

lua_State* calling_state() {
  return current_state;
}

int call_protected(lua_State* L, int (*body)(lua_State*)) {
  std::string message;
  bool interrupted = false;
  {
    CallingState calling(L);
    try {
      return body(L);
    } catch (const std::exception&) {  // Lua's own errors are not std::exceptions
      message = exception_message(interrupted);
    }
  }
  // The name the function was registered under: the function the user called, whatever layer
  // threw.
  if (lua_type(L, lua_upvalueindex(1)) == LUA_TSTRING)
    message = std::string(lua_tostring(L, lua_upvalueindex(1))) + ": " + message;
  luaL_where(L, 1);
  lua_pushstring(L, message.c_str());
  lua_concat(L, 2);
  if (interrupted) {
    clear_interrupt();
    push_interrupt_error(L, lua_tostring(L, -1));
  }
  return lua_error(L);
}

void set_function(lua_State* L, int table_index, const char* key, lua_CFunction function,
                  const FunctionSpec& spec) {
  table_index = lua_absindex(L, table_index);
  push_named_function(L, spec.name, function, &spec);
  lua_setfield(L, table_index, key);
}

void detail::define_class(lua_State* L, const ClassSpec& spec, const char* prefix,
                          const std::vector<Method>& methods, lua_CFunction to_string,
                          lua_CFunction gc) {
  luaL_newmetatable(L, spec.name.c_str());  // sets __name
  int meta = lua_gettop(L);
  lua_newtable(L);  // __index: the methods
  int index = lua_gettop(L);
  lua_newtable(L);  // __methods: names in registration order, for help()
  int order = lua_gettop(L);
  for (const auto& method : methods) {
    bool metamethod = method.name[0] == '_' && method.name[1] == '_';
    push_named_function(L, std::string(prefix) + ":" + method.name, method.function, method.spec);
    lua_setfield(L, metamethod ? meta : index, method.name);
    if (!metamethod) {
      lua_pushstring(L, method.name);
      lua_rawseti(L, order, static_cast<lua_Integer>(lua_rawlen(L, order)) + 1);
    }
  }
  lua_setfield(L, meta, "__methods");
  guard_methods(L, spec.name);
  lua_setfield(L, meta, "__index");
  lua_pushlightuserdata(L, const_cast<ClassSpec*>(&spec));
  lua_setfield(L, meta, kClassField);
  lua_pushcfunction(L, gc);
  lua_setfield(L, meta, "__gc");
  lua_pushcfunction(L, to_string);
  lua_setfield(L, meta, "__tostring");
  lua_pushstring(L, spec.name.c_str());  // getmetatable(object) gives the class name only
  lua_setfield(L, meta, "__metatable");
  lua_pop(L, 1);
}

Registered find_registered(lua_State* L, int index) {
  index = lua_absindex(L, index);
  Registered found;
  if (!lua_isfunction(L, index)) return found;
  push_registry(L);
  lua_pushvalue(L, index);
  if (lua_rawget(L, -2) == LUA_TTABLE) {
    lua_getfield(L, -1, "name");
    found.name = lua_tostring(L, -1);
    lua_getfield(L, -2, "spec");
    found.spec = static_cast<const FunctionSpec*>(lua_touserdata(L, -1));
    lua_pop(L, 2);
  }
  lua_pop(L, 2);
  return found;
}

const ClassSpec* find_class(lua_State* L, int index) {
  if (lua_type(L, index) != LUA_TUSERDATA || !lua_getmetatable(L, index)) return nullptr;
  lua_pushstring(L, kClassField);
  lua_rawget(L, -2);
  const auto* spec = static_cast<const ClassSpec*>(lua_touserdata(L, -1));
  lua_pop(L, 2);
  return spec;
}

namespace {
// The methods of the class whose metatable is on top of the stack (popped), in registration
// order.
std::vector<Registered> metatable_methods(lua_State* L) {
  std::vector<Registered> result;
  int meta = lua_gettop(L);
  lua_pushstring(L, "__methods");
  lua_rawget(L, meta);
  lua_pushstring(L, "__index");
  lua_rawget(L, meta);
  if (lua_istable(L, -2) && lua_istable(L, -1)) {
    lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, -2));
    for (lua_Integer i = 1; i <= count; ++i) {
      lua_rawgeti(L, -2, i);
      lua_rawget(L, -2);  // the method function
      result.push_back(find_registered(L, -1));
      lua_pop(L, 1);
    }
  }
  lua_settop(L, meta - 1);
  return result;
}
}  // namespace

std::vector<Registered> class_methods(lua_State* L, int index) {
  if (lua_istable(L, index)) {  // a class's metatable (push_class_metatable)
    lua_pushvalue(L, index);
    return metatable_methods(L);
  }
  if (!find_class(L, index) || !lua_getmetatable(L, index)) return {};
  return metatable_methods(L);
}

bool push_class_metatable(lua_State* L, const std::string& class_name) {
  if (luaL_getmetatable(L, class_name.c_str()) == LUA_TTABLE) {
    lua_pushstring(L, kClassField);
    const bool is_class = lua_rawget(L, -2) == LUA_TLIGHTUSERDATA;
    lua_pop(L, 1);
    if (is_class) return true;
  }
  lua_pop(L, 1);
  return false;
}

const ClassSpec* metatable_class(lua_State* L, int meta) {
  lua_pushstring(L, kClassField);
  lua_rawget(L, meta);
  const auto* spec = static_cast<const ClassSpec*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return spec;
}

std::vector<RegisteredClass> registered_classes(lua_State* L) {
  std::vector<RegisteredClass> classes;
  lua_pushnil(L);
  while (lua_next(L, LUA_REGISTRYINDEX)) {
    if (lua_type(L, -2) == LUA_TSTRING && lua_istable(L, -1)) {
      lua_pushstring(L, kClassField);
      lua_rawget(L, -2);
      const auto* spec = static_cast<const ClassSpec*>(lua_touserdata(L, -1));
      lua_pop(L, 1);
      if (spec) {
        lua_pushvalue(L, -1);
        classes.push_back({spec, metatable_methods(L)});
      }
    }
    lua_pop(L, 1);
  }
  std::sort(classes.begin(), classes.end(), [](const RegisteredClass& a, const RegisteredClass& b) {
    return a.spec->name < b.spec->name;
  });
  return classes;
}

std::vector<Registered> registered_functions(lua_State* L) {
  std::vector<Registered> functions;
  push_registry(L);
  lua_pushnil(L);
  while (lua_next(L, -2)) {
    const Registered found = find_registered(L, -2);
    if (!found.name.empty()) functions.push_back(found);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  std::sort(functions.begin(), functions.end(),
            [](const Registered& a, const Registered& b) { return a.name < b.name; });
  return functions;
}

void detail::type_error(lua_State* L, int index, const std::string& parameter,
                        const std::string& expected) {
  throw InputError(parameter, "a " + expected, describe_value(L, index));
}

}  // namespace hoplab::lua
