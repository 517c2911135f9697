#include "terrain_arg.hpp"

#include <cmath>
#include <string>

#include "callback.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/binding.hpp"

namespace hoplab::lua {
namespace {

// h(x) evaluated by calling back into Lua (callback.hpp): only on the thread that runs Lua.
class LuaFunctionTerrain final : public Terrain {
 public:
  LuaFunctionTerrain(lua_State* L, int index) : function_(L, index) {}

  double height(double x) const override {
    const double h = function_.call_number(
        [x](lua_State* L) {
          lua_pushnumber(L, x);
          return 1;
        },
        "terrain", "a function returning a number (height in m)", "at x = " + format_number(x));
    if (!std::isfinite(h))
      throw InputError("terrain", "a function returning a finite height",
                       format_number(h) + " at x = " + format_number(x));
    return h;
  }
  bool thread_safe() const override { return false; }
  nlohmann::json identity() const override { return function_.identity(); }

 private:
  LuaCallback function_;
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
    case LUA_TNIL: {
      // Flat ground at 0 is immutable: one for every call that gives none (no allocation).
      static const std::shared_ptr<const Terrain> flat = std::make_shared<const FlatTerrain>(0.0);
      return flat;
    }
    case LUA_TNUMBER:
      return std::make_shared<FlatTerrain>(check_number(L, index, "terrain"));
    case LUA_TFUNCTION:
      return std::make_shared<LuaFunctionTerrain>(L, index);
    default:
      if (auto* terrain = test_object<std::shared_ptr<const Terrain>>(L, index)) return *terrain;
      throw InputError("terrain", "a number (flat ground height), a hop.Terrain or a function h(x)",
                       describe_value(L, index));
  }
}

std::shared_ptr<const Terrain> read_terrain_option(Options& options, int fallback_index) {
  lua_State* L = options.state();
  if (options.push("terrain") == LUA_TNIL && fallback_index != 0) {
    lua_pop(L, 1);
    lua_pushvalue(L, fallback_index);
  }
  auto terrain = read_terrain(L, -1);
  lua_pop(L, 1);
  return terrain;
}

Param terrain_param(const std::string& fallback, const std::string& doc) {
  return value("terrain", "number | hop.Terrain | function h(x)", fallback, doc);
}

}  // namespace hoplab::lua
