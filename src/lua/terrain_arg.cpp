#include "hoplab/lua/terrain_arg.hpp"

#include <cmath>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"

namespace hoplab::lua {
namespace {

// h(x) evaluated by calling back into Lua; only usable on the thread that runs the script.
class LuaFunctionTerrain final : public Terrain {
 public:
  LuaFunctionTerrain(lua_State* L, int index) : L_(L) {
    lua_pushvalue(L, index);
    ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
  }
  ~LuaFunctionTerrain() override { luaL_unref(L_, LUA_REGISTRYINDEX, ref_); }

  double height(double x) const override {
    lua_rawgeti(L_, LUA_REGISTRYINDEX, ref_);
    lua_pushnumber(L_, x);
    lua_call(L_, 1, 1);  // errors propagate to the script
    if (lua_type(L_, -1) != LUA_TNUMBER) {
      std::string got = describe_value(L_, -1);
      lua_pop(L_, 1);
      throw InputError("terrain", "a function returning a number (height in m)",
                       got + " at x = " + format_number(x));
    }
    double h = lua_tonumber(L_, -1);
    lua_pop(L_, 1);
    if (!std::isfinite(h))
      throw InputError("terrain", "a function returning a finite height",
                       format_number(h) + " at x = " + format_number(x));
    return h;
  }
  bool thread_safe() const override { return false; }

 private:
  lua_State* L_;
  int ref_;
};

}  // namespace

void push_terrain(lua_State* L, std::shared_ptr<const Terrain> terrain) {
  push_object(L, std::make_unique<std::shared_ptr<const Terrain>>(std::move(terrain)),
              kTerrainClass);
}

std::shared_ptr<const Terrain> read_terrain(lua_State* L, int index) {
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNONE:
    case LUA_TNIL:
      return std::make_shared<FlatTerrain>(0.0);
    case LUA_TNUMBER:
      return std::make_shared<FlatTerrain>(check_number(L, index, "terrain"));
    case LUA_TFUNCTION:
      return std::make_shared<LuaFunctionTerrain>(L, index);
    case LUA_TUSERDATA:
      if (auto* terrain = test_object<std::shared_ptr<const Terrain>>(L, index, kTerrainClass))
        return *terrain;
      [[fallthrough]];
    default:
      throw InputError("terrain", "a number (flat ground height), a hop.Terrain or a function h(x)",
                       describe_value(L, index));
  }
}

}  // namespace hoplab::lua

namespace hoplab::lua {

std::shared_ptr<const Terrain> read_terrain_option(Options& options) {
  options.push("terrain");
  auto terrain = read_terrain(options.state(), -1);
  lua_pop(options.state(), 1);
  return terrain;
}

}  // namespace hoplab::lua
