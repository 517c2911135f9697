// hop.terrain: flat, steps, from_csv, random_steps, and the Terrain class (t:height(x),
// t:profile()). Any model or simulation takes these, a number or a Lua function as terrain.
#include <cmath>
#include <cstdint>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const Terrain& check_terrain(lua_State* L, int index) {
  return *check_object<std::shared_ptr<const Terrain>>(L, index, kTerrainClass, "self");
}

const FunctionSpec& flat_spec() {
  static const FunctionSpec spec{"hop.terrain.flat",
                                 "flat ground",
                                 {number("h", "m", "0", "ground height")},
                                 CallShape::positional,
                                 "a hop.Terrain",
                                 nullptr,
                                 nullptr,
                                 "ground = hop.terrain.flat(0.05)"};
  return spec;
}

int terrain_flat(lua_State* L) {
  push_terrain(L, std::make_shared<FlatTerrain>(Arguments(L, flat_spec()).number(1)));
  return 1;
}

const std::vector<Param>& step_fields() {
  static const std::vector<Param> fields = {
      number("x", "m", Param::kRequired, "where this height starts (ascending)"),
      number("h", "m", Param::kRequired, "ground height from x on")};
  return fields;
}

const FunctionSpec& steps_spec() {
  static const FunctionSpec spec{
      "hop.terrain.steps",
      "piecewise-constant ground: height h from x on, with vertical risers between (Fig. 4)",
      {value("steps", "list of {x=, h=}", Param::kRequired,
             "the steps in ascending x; the first h holds before the first x too")},
      CallShape::positional,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.steps{{x = 0, h = 0}, {x = 1.25, h = -0.08}, {x = 2.65, h = 0.08}}"};
  return spec;
}

int terrain_steps(lua_State* L) {
  Arguments(L, steps_spec());
  if (!lua_istable(L, 1)) throw InputError("steps", "a list of {x=, h=}", describe_value(L, 1));
  std::vector<TerrainStep> steps;
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, 1));
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_rawgeti(L, 1, i);
    Options step(L, -1, step_fields(), "steps[" + std::to_string(i) + "].");
    lua_pop(L, 1);
    steps.push_back({step.number("x"), step.number("h")});
    step.finish();
  }
  push_terrain(L, std::make_shared<PolylineTerrain>(step_terrain(steps)));
  return 1;
}

const FunctionSpec& from_csv_spec() {
  static const FunctionSpec spec{
      "hop.terrain.from_csv",
      "a ground profile from a CSV file with columns x and h (m), linear between the points",
      {text("path", Param::kRequired, "the CSV file")},
      CallShape::positional,
      "a hop.Terrain"};
  return spec;
}

int terrain_from_csv(lua_State* L) {
  const std::string path = Arguments(L, from_csv_spec()).string(1);
  push_terrain(L, std::make_shared<PolylineTerrain>(read_terrain_csv(path)));
  return 1;
}

const FunctionSpec& random_steps_spec() {
  static const FunctionSpec spec{
      "hop.terrain.random_steps",
      "random steps of the given width, heights uniform in [-max_height, max_height], after a "
      "flat run-up; the same seed gives the same terrain",
      {number("seed", "", "1", "random seed (64-bit Mersenne Twister)",
              Rule::whole(0, 9007199254740992.0)),
       number("length", "m", Param::kRequired, "length of the stepped part",
              Rule::open_closed(0, 1e6)),
       number("width", "m", Param::kRequired, "width of each step", Rule::positive()),
       number("max_height", "m", Param::kRequired, "largest step height", Rule::closed(0, 10))},
      CallShape::options,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.random_steps{seed = 7, length = 10, width = 0.6, max_height = 0.05}"};
  return spec;
}

int terrain_random_steps(lua_State* L) {
  Options options(L, 1, random_steps_spec());
  const auto seed = static_cast<std::uint64_t>(options.number("seed"));  // whole, in [0, 2^53]
  const double length = options.number("length");
  const double width = options.number("width");
  const double max_height = options.number("max_height");
  options.finish();
  push_terrain(
      L, std::make_shared<PolylineTerrain>(random_step_terrain(seed, length, width, max_height)));
  return 1;
}

const FunctionSpec& height_spec() {
  static const FunctionSpec spec{"terrain:height",
                                 "the ground height under x",
                                 {number("x", "m", Param::kRequired, "position")},
                                 CallShape::positional,
                                 "h (m)"};
  return spec;
}

int terrain_height(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  lua_pushnumber(L, terrain.height(Arguments(L, height_spec(), 2).number(2)));
  return 1;
}

const FunctionSpec& profile_spec() {
  static const std::vector<Field> columns = {{"x", "m", "position"}, {"h", "m", "ground height"}};
  static const FunctionSpec spec{
      "terrain:profile",
      "the profile between x_min and x_max as rows x, h: the exact corners of a step or CSV "
      "profile, samples every mm of a function (a run's Lua terrain)",
      {number("x_min", "m", "0", "start"), number("x_max", "m", "10", "end")},
      CallShape::options,
      "a hop.Trace with columns x, h (to plot)",
      nullptr,
      &columns};
  return spec;
}

// Vertices (x, h) between x_min and x_max: the exact corners of a profile, samples otherwise.
int terrain_profile(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  Options options(L, 2, profile_spec(), true);
  const double x_min = options.number("x_min");
  const double x_max = options.number("x_max");
  options.finish();
  if (!(x_max > x_min))
    throw InputError("x_max", "> x_min = " + format_number(x_min), format_number(x_max));
  if ((x_max - x_min) / Terrain::sample_spacing > 1e7)
    throw InputError("x_max", "within 10 km of x_min", format_number(x_max));
  Trace trace({"x", "h"});
  trace.push({x_min, terrain.height(x_min)});
  if (const std::vector<TerrainVertex>* profile = terrain.profile()) {
    for (const TerrainVertex& v : *profile)
      if (v.x > x_min && v.x < x_max) trace.push({v.x, v.h});
  } else if (!terrain.flat(nullptr)) {
    const auto samples = static_cast<long>((x_max - x_min) / Terrain::sample_spacing);
    for (long i = 1; i < samples; ++i) {
      const double x = x_min + static_cast<double>(i) * Terrain::sample_spacing;
      trace.push({x, terrain.height(x)});
    }
  }
  trace.push({x_max, terrain.height(x_max)});
  push_trace(L, std::move(trace));
  return 1;
}

int terrain_tostring(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  double h;
  if (terrain.flat(&h))
    lua_pushstring(L, ("hop.Terrain(flat at " + display_number(h) + " m)").c_str());
  else if (const auto* profile = terrain.profile())
    lua_pushstring(
        L, ("hop.Terrain(profile of " + std::to_string(profile->size()) + " points)").c_str());
  else
    lua_pushstring(L, "hop.Terrain");
  return 1;
}

}  // namespace

void open_terrain(lua_State* L, int hop) {
  static const ClassSpec terrain_class{kTerrainClass,
                                       "a ground profile y = h(x) for models and simulations"};
  define_class<std::shared_ptr<const Terrain>>(
      L, terrain_class, "terrain",
      {{"height", protected_function<terrain_height>, &height_spec()},
       {"profile", protected_function<terrain_profile>, &profile_spec()}},
      protected_function<terrain_tostring>);
  lua_newtable(L);
  int terrain = lua_gettop(L);
  set_function(L, terrain, "flat", protected_function<terrain_flat>, flat_spec());
  set_function(L, terrain, "steps", protected_function<terrain_steps>, steps_spec());
  set_function(L, terrain, "from_csv", protected_function<terrain_from_csv>, from_csv_spec());
  set_function(L, terrain, "random_steps", protected_function<terrain_random_steps>,
               random_steps_spec());
  lua_setfield(L, hop, "terrain");
}

}  // namespace hoplab::lua
