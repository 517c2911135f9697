#pragma once
// A Runtime per test, with helpers to run a chunk and read its result or error.
#include <gtest/gtest.h>

#include <string>

#include "hoplab/lua/runtime.hpp"

namespace hoplab::lua {

class LuaTest : public ::testing::Test {
 protected:
  LuaTest() : runtime_({{}, "test", {}}) {}
  lua_State* L() { return runtime_.state(); }

  // Runs `chunk` ("return ..." for a value); the value's tostring, or "ERROR: message".
  std::string eval(const std::string& chunk) {
    lua_State* L = runtime_.state();
    int top = lua_gettop(L);
    std::string text;
    if (luaL_loadbuffer(L, chunk.data(), chunk.size(), "=test") != LUA_OK ||
        runtime_.call(0, 1) != LUA_OK) {
      text = std::string("ERROR: ") + lua_tostring(L, -1);
    } else {
      text = luaL_tolstring(L, -1, nullptr);
    }
    lua_settop(L, top);
    return text;
  }
  // The first line of an error (the traceback follows it).
  std::string error_of(const std::string& chunk) {
    std::string text = eval(chunk);
    if (text.rfind("ERROR: ", 0) != 0) return "no error, got " + text;
    return text.substr(7, text.find('\n') - 7);
  }

  Runtime runtime_;
};

}  // namespace hoplab::lua
