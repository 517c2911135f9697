#include "hoplab/lua/binding.hpp"

#include <exception>
#include <new>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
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

std::vector<Registered> class_methods(lua_State* L, int index) {
  std::vector<Registered> result;
  if (!find_class(L, index) || !lua_getmetatable(L, index)) return result;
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

void detail::type_error(lua_State* L, int index, const std::string& parameter,
                        const std::string& expected) {
  throw InputError(parameter, "a " + expected, describe_value(L, index));
}

}  // namespace hoplab::lua
