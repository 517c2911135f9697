#pragma once
// A Runtime per test, with helpers to run a chunk and read its result or error.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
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
    if (luaL_loadbufferx(L, chunk.data(), chunk.size(), "=test", "t") != LUA_OK ||
        runtime_.call(0, 1) != LUA_OK) {
      text = std::string("ERROR: ") + luaL_tolstring(L, -1, nullptr);  // interrupts are objects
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

  // Runs `chunk`, which returns a table of named results (numbers, booleans, strings), so a
  // test asserts each clause on its own: results("return {y = r.y, ok = r.ok}").
  struct Results {
    std::map<std::string, std::string> text;
    std::map<std::string, double> number;
    std::string error;  // non-empty when the chunk failed or returned no table

    double num(const std::string& name) const {
      auto it = number.find(name);
      EXPECT_NE(it, number.end()) << "no number result " << name << " " << error;
      return it == number.end() ? NAN : it->second;
    }
    std::string str(const std::string& name) const {
      auto it = text.find(name);
      EXPECT_NE(it, text.end()) << "no result " << name << " " << error;
      return it == text.end() ? "" : it->second;
    }
    bool flag(const std::string& name) const { return str(name) == "true"; }
  };

  Results results(const std::string& chunk) {
    lua_State* L = runtime_.state();
    const int top = lua_gettop(L);
    Results out;
    if (luaL_loadbufferx(L, chunk.data(), chunk.size(), "=test", "t") != LUA_OK ||
        runtime_.call(0, 1) != LUA_OK) {
      out.error = luaL_tolstring(L, -1, nullptr);
    } else if (!lua_istable(L, -1)) {
      out.error = "the chunk returned no table";
    } else {
      lua_pushnil(L);
      while (lua_next(L, -2)) {
        if (lua_type(L, -2) == LUA_TSTRING) {
          const std::string key = lua_tostring(L, -2);
          if (lua_type(L, -1) == LUA_TNUMBER) out.number[key] = lua_tonumber(L, -1);
          out.text[key] = luaL_tolstring(L, -1, nullptr);
          lua_pop(L, 1);
        }
        lua_pop(L, 1);
      }
    }
    lua_settop(L, top);
    EXPECT_EQ(out.error, "");
    return out;
  }

  Runtime runtime_;
};

}  // namespace hoplab::lua
