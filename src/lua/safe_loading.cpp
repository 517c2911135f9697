#include "safe_loading.hpp"

#include <cstring>

namespace hoplab::lua {
namespace {

constexpr const char* kRefused = "binary (precompiled) chunks are refused; hoplab runs Lua source";

// load(chunk, name, mode, env) and loadfile(name, mode, env) with mode forced to "t". The
// original function is upvalue 1; `mode_arg` is the position of the mode argument.
int text_only(lua_State* L, int mode_arg) {
  if (lua_type(L, mode_arg) == LUA_TSTRING && !std::strchr(lua_tostring(L, mode_arg), 't'))
    return luaL_error(L, "%s", kRefused);
  const int given = lua_gettop(L);
  const int nargs = given > mode_arg ? given : mode_arg;
  lua_settop(L, nargs);
  lua_pushstring(L, "t");
  lua_replace(L, mode_arg);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, nargs, LUA_MULTRET);
  return lua_gettop(L);
}

int safe_load(lua_State* L) {
  return text_only(L, 3);
}

int safe_loadfile(lua_State* L) {
  return text_only(L, 2);
}

int safe_dofile(lua_State* L) {
  const char* name = luaL_optstring(L, 1, nullptr);
  lua_settop(L, 1);
  if (luaL_loadfilex(L, name, "t") != LUA_OK) return lua_error(L);
  lua_call(L, 0, LUA_MULTRET);
  return lua_gettop(L) - 1;
}

// package.searchers[2] for text only: the file package.searchpath finds on package.path.
int text_searcher(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "searchpath");
  lua_pushstring(L, name);
  lua_getfield(L, -3, "path");
  lua_call(L, 2, 2);
  if (lua_isnil(L, -2)) return 1;  // the message of the paths tried
  const char* file = lua_tostring(L, -2);
  if (luaL_loadfilex(L, file, "t") != LUA_OK)
    return luaL_error(L, "error loading module '%s' from file '%s':\n\t%s", name, file,
                      lua_tostring(L, -1));
  lua_pushstring(L, file);
  return 2;
}

void wrap_global(lua_State* L, const char* name, lua_CFunction wrapper) {
  lua_getglobal(L, name);
  lua_pushcclosure(L, wrapper, 1);
  lua_setglobal(L, name);
}

}  // namespace

void restrict_chunk_loading(lua_State* L) {
  wrap_global(L, "load", safe_load);
  wrap_global(L, "loadfile", safe_loadfile);
  lua_pushcfunction(L, safe_dofile);
  lua_setglobal(L, "dofile");
  lua_getglobal(L, "package");
  if (lua_istable(L, -1)) {
    lua_getfield(L, -1, "searchers");
    lua_rawgeti(L, -1, 1);  // package.preload
    lua_createtable(L, 2, 0);
    lua_insert(L, -2);
    lua_rawseti(L, -2, 1);
    lua_pushcfunction(L, text_searcher);
    lua_rawseti(L, -2, 2);
    lua_setfield(L, -3, "searchers");
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}

}  // namespace hoplab::lua
