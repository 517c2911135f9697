// hop.terrain: flat, steps, from_csv, random_steps, and the Terrain class (t:height(x),
// t:profile()). Any model or simulation takes these, a number or a Lua function as terrain.
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/terrain_arg.hpp"
#include "hoplab/plan/polyline_terrain.hpp"

namespace hoplab::lua {
namespace {

const Terrain& check_terrain(lua_State* L, int index) {
  return *check_object<std::shared_ptr<const Terrain>>(L, index, kTerrainClass, "self");
}

int terrain_flat(lua_State* L) {
  double h = lua_isnoneornil(L, 1) ? 0.0 : check_number(L, 1, "h");
  push_terrain(L, std::make_shared<FlatTerrain>(h));
  return 1;
}

int terrain_steps(lua_State* L) {
  if (!lua_istable(L, 1)) throw InputError("steps", "a list of {x=, h=}", describe_value(L, 1));
  std::vector<TerrainStep> steps;
  lua_Integer count = luaL_len(L, 1);
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_geti(L, 1, i);
    Options step(L, -1, false, "steps[" + std::to_string(i) + "].");
    steps.push_back({step.required_number("x"), step.required_number("h")});
    step.finish();
    lua_pop(L, 1);
  }
  push_terrain(L, std::make_shared<PolylineTerrain>(step_terrain(steps)));
  return 1;
}

int terrain_from_csv(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) throw InputError("path", "a file name", describe_value(L, 1));
  push_terrain(L, std::make_shared<PolylineTerrain>(read_terrain_csv(lua_tostring(L, 1))));
  return 1;
}

int terrain_random_steps(lua_State* L) {
  Options options(L, 1);
  double seed = options.number("seed", 1);
  if (seed != std::floor(seed) || seed < 0 || seed > 9007199254740992.0)
    throw InputError("seed", "a whole number >= 0", format_number(seed));
  double length = options.required_number("length");
  double width = options.required_number("width");
  double max_height = options.required_number("max_height");
  options.finish();
  push_terrain(L, std::make_shared<PolylineTerrain>(random_step_terrain(
                      static_cast<std::uint64_t>(seed), length, width, max_height)));
  return 1;
}

int terrain_height(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  lua_pushnumber(L, terrain.height(check_number(L, 2, "x")));
  return 1;
}

// Vertices (x, h) between x_min and x_max: the profile's exact corners.
int terrain_profile(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  Options options(L, 2);
  double x_min = options.number("x_min", 0.0);
  double x_max = options.number("x_max", 10.0);
  options.finish();
  if (!(x_max > x_min))
    throw InputError("x_max", "> x_min = " + format_number(x_min), format_number(x_max));
  Trace trace({"x", "h"});
  trace.push({x_min, terrain.height(x_min)});
  if (const std::vector<TerrainVertex>* profile = terrain.profile())
    for (const TerrainVertex& v : *profile)
      if (v.x > x_min && v.x < x_max) trace.push({v.x, v.h});
  trace.push({x_max, terrain.height(x_max)});
  push_trace(L, std::move(trace));
  return 1;
}

int terrain_tostring(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  double h;
  if (terrain.flat(&h))
    lua_pushstring(L, ("hop.Terrain(flat at " + format_number(h) + " m)").c_str());
  else if (const auto* polyline = dynamic_cast<const PolylineTerrain*>(&terrain))
    lua_pushstring(
        L, ("hop.Terrain(profile of " + std::to_string(polyline->vertices().size()) + " points)")
               .c_str());
  else
    lua_pushstring(L, "hop.Terrain");
  return 1;
}

}  // namespace

void open_terrain(lua_State* L, int hop) {
  define_class<std::shared_ptr<const Terrain>>(
      L, kTerrainClass, "terrain",
      {"hop.Terrain", "a ground profile y = h(x) for models and simulations"},
      {
          {"height",
           protected_function<terrain_height>,
           {"terrain:height(x) -> h", "ground height (m) under x"}},
          {"profile",
           protected_function<terrain_profile>,
           {"terrain:profile{x_min=0, x_max=10} -> trace", "the profile as x, h rows (to plot)"}},
      },
      protected_function<terrain_tostring>);
  lua_newtable(L);
  int terrain = lua_gettop(L);
  set_function(L, terrain, "flat", protected_function<terrain_flat>,
               {"hop.terrain.flat(h=0) -> terrain", "flat ground at height h (m)"});
  set_function(L, terrain, "steps", protected_function<terrain_steps>,
               {"hop.terrain.steps{{x=, h=}, ...} -> terrain",
                "piecewise constant: height h from x on (Fig. 4)"});
  set_function(L, terrain, "from_csv", protected_function<terrain_from_csv>,
               {"hop.terrain.from_csv(path) -> terrain",
                "profile from a CSV with columns x, h (m), linear between points"});
  set_function(L, terrain, "random_steps", protected_function<terrain_random_steps>,
               {"hop.terrain.random_steps{seed=1, length=, width=, max_height=} -> terrain",
                "steps of the given width, heights uniform in +-max_height, flat run-up"});
  lua_setfield(L, hop, "terrain");
}

}  // namespace hoplab::lua
