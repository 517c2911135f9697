#include "hoplab/lua/binding.hpp"

#include <exception>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"

namespace hoplab::lua {
namespace {

// Registry table: function value -> {signature, summary}; weak keys.
constexpr const char* kDocRegistry = "hoplab.docs";

void push_doc_registry(lua_State* L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, kDocRegistry) == LUA_TTABLE) return;
  lua_pop(L, 1);
  lua_newtable(L);
  lua_newtable(L);
  lua_pushstring(L, "k");
  lua_setfield(L, -2, "__mode");
  lua_setmetatable(L, -2);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, kDocRegistry);
}

void push_doc(lua_State* L, const FunctionDoc& doc) {
  lua_createtable(L, 0, 2);
  lua_pushstring(L, doc.signature.c_str());
  lua_setfield(L, -2, "signature");
  lua_pushstring(L, doc.summary.c_str());
  lua_setfield(L, -2, "summary");
}

// Registers the doc of the value on top of the stack (left there).
void register_doc(lua_State* L, const FunctionDoc& doc) {
  push_doc_registry(L);
  lua_pushvalue(L, -2);
  push_doc(L, doc);
  lua_rawset(L, -3);
  lua_pop(L, 1);
}

FunctionDoc read_doc(lua_State* L, int index) {
  index = lua_absindex(L, index);
  FunctionDoc doc;
  if (!lua_istable(L, index)) return doc;
  lua_getfield(L, index, "signature");
  if (lua_isstring(L, -1)) doc.signature = lua_tostring(L, -1);
  lua_getfield(L, index, "summary");
  if (lua_isstring(L, -1)) doc.summary = lua_tostring(L, -1);
  lua_pop(L, 2);
  return doc;
}

}  // namespace

int call_protected(lua_State* L, int (*body)(lua_State*)) {
  std::string message;
  try {
    return body(L);
  } catch (const std::bad_alloc&) {
    message = "out of memory";
  } catch (const std::exception& error) {  // Lua's own errors are not std::exceptions
    message = error.what();
  }
  // The name the function was registered under (set_function, define_class): the function the
  // user called, whatever layer threw.
  if (lua_type(L, lua_upvalueindex(1)) == LUA_TSTRING)
    message = std::string(lua_tostring(L, lua_upvalueindex(1))) + ": " + message;
  luaL_where(L, 1);
  lua_pushstring(L, message.c_str());
  lua_concat(L, 2);
  return lua_error(L);
}

namespace {

// "hop.slip" from "hop.slip{m=, ...} -> slip": the qualified name a signature starts with.
std::string signature_name(const std::string& signature) {
  return signature.substr(0, signature.find_first_of("{( "));
}

// Pushes `function` as a closure whose upvalue is its user-facing name, with its doc.
void push_named_function(lua_State* L, const std::string& qualified_name, lua_CFunction function,
                         const FunctionDoc& doc) {
  lua_pushstring(L, qualified_name.c_str());
  lua_pushcclosure(L, function, 1);
  register_doc(L, doc);
}

}  // namespace

void set_function(lua_State* L, int table_index, const char* name, lua_CFunction function,
                  FunctionDoc doc) {
  table_index = lua_absindex(L, table_index);
  push_named_function(L, signature_name(doc.signature), function, doc);
  lua_setfield(L, table_index, name);
}

void detail::define_class(lua_State* L, const char* class_name, const char* prefix,
                          const FunctionDoc& class_doc, const std::vector<Method>& methods,
                          lua_CFunction to_string, lua_CFunction gc) {
  luaL_newmetatable(L, class_name);  // sets __name
  int meta = lua_gettop(L);
  lua_newtable(L);  // __index: the methods
  int index = lua_gettop(L);
  lua_newtable(L);  // __methods: names in registration order, for help()
  int order = lua_gettop(L);
  for (const auto& method : methods) {
    bool metamethod = method.name[0] == '_' && method.name[1] == '_';
    push_named_function(L, std::string(prefix) + ":" + method.name, method.function, method.doc);
    lua_setfield(L, metamethod ? meta : index, method.name);
    if (!metamethod) {
      lua_pushstring(L, method.name);
      lua_rawseti(L, order, static_cast<lua_Integer>(lua_rawlen(L, order)) + 1);
    }
  }
  lua_setfield(L, meta, "__methods");
  lua_setfield(L, meta, "__index");
  push_doc(L, class_doc);
  lua_setfield(L, meta, "__doc");
  lua_pushcfunction(L, gc);
  lua_setfield(L, meta, "__gc");
  lua_pushcfunction(L, to_string);
  lua_setfield(L, meta, "__tostring");
  lua_pop(L, 1);
}

FunctionDoc find_function_doc(lua_State* L, int index) {
  index = lua_absindex(L, index);
  push_doc_registry(L);
  lua_pushvalue(L, index);
  lua_rawget(L, -2);
  FunctionDoc doc = read_doc(L, -1);
  lua_pop(L, 2);
  return doc;
}

std::vector<std::pair<std::string, FunctionDoc>> class_methods(lua_State* L, int index) {
  std::vector<std::pair<std::string, FunctionDoc>> result;
  if (!lua_getmetatable(L, index)) return result;
  int meta = lua_gettop(L);
  lua_getfield(L, meta, "__methods");
  lua_getfield(L, meta, "__index");
  if (lua_istable(L, -2) && lua_istable(L, -1)) {
    lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, -2));
    for (lua_Integer i = 1; i <= count; ++i) {
      lua_rawgeti(L, -2, i);
      std::string name = lua_tostring(L, -1);
      lua_gettable(L, -2);  // the method function
      result.emplace_back(name, find_function_doc(L, -1));
      lua_pop(L, 1);
    }
  }
  lua_settop(L, meta - 1);
  return result;
}

FunctionDoc class_doc(lua_State* L, int index) {
  FunctionDoc doc;
  if (!lua_getmetatable(L, index)) return doc;
  lua_getfield(L, -1, "__doc");
  doc = read_doc(L, -1);
  lua_pop(L, 2);
  return doc;
}

void detail::type_error(lua_State* L, int index, const char* parameter, const char* expected) {
  std::string got = luaL_typename(L, index);
  if (luaL_getmetafield(L, index, "__name") == LUA_TSTRING) {
    got = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  throw InputError(parameter, std::string("a ") + expected, got);
}

}  // namespace hoplab::lua
