#include "hoplab/lua/sandbox.hpp"

#include <initializer_list>

namespace hoplab::lua {
namespace {

void remove_fields(lua_State* L, const char* library, std::initializer_list<const char*> names) {
  if (lua_getglobal(L, library) == LUA_TTABLE)
    for (const char* name : names) {
      lua_pushnil(L);
      lua_setfield(L, -2, name);
    }
  lua_pop(L, 1);
}

}  // namespace

void remove_system_access(lua_State* L) {
  remove_fields(L, "os", {"execute", "remove", "rename", "tmpname", "exit"});
  remove_fields(L, "io", {"open", "popen", "lines", "input", "output"});
  remove_fields(L, "package", {"loadlib"});
  for (const char* name : {"debug", "loadfile", "dofile"}) {
    lua_pushnil(L);
    lua_setglobal(L, name);
  }
  // require reads modules from files too: no searcher is left (modules already loaded stay).
  lua_getglobal(L, "package");
  if (lua_istable(L, -1)) {
    lua_newtable(L);
    lua_setfield(L, -2, "searchers");
  }
  lua_pop(L, 1);
}

}  // namespace hoplab::lua
