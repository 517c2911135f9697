// hop.terrain: flat, steps, from_csv, random_steps, polyline, slope, stairs, gaps, mixed, and
// the Terrain class (t:height(x), t:profile(), t:gaps()). Any model or simulation takes these, a
// number or a Lua function as terrain.
#include <cmath>
#include <cstdint>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/core/mixed_terrain.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/core/shaped_terrain.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "parameter_options.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const Terrain& check_terrain(lua_State* L, int index) {
  return *check_object<std::shared_ptr<const Terrain>>(L, index, kTerrainClass, "self");
}

// A list option of pairs {a, b} of numbers (gaps {begin, end}, points {x, h}); absent: empty.
std::vector<std::pair<double, double>> read_pairs(Options& options, const char* key,
                                                  const char* pair_text) {
  lua_State* L = options.state();
  std::vector<std::pair<double, double>> pairs;
  const std::string name = options.prefix() + key;
  const int type = options.push(key);
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return pairs;
  }
  if (type != LUA_TTABLE)
    throw InputError(name, std::string("a list of ") + pair_text, describe_value(L, -1));
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, -1));
  for (lua_Integer i = 1; i <= count; ++i) {
    const std::string at = name + "[" + std::to_string(i) + "]";
    lua_rawgeti(L, -1, i);
    if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 2)
      throw InputError(at, std::string(pair_text) + " (two numbers)", describe_value(L, -1));
    lua_rawgeti(L, -1, 1);
    lua_rawgeti(L, -2, 2);
    if (!lua_isnumber(L, -2) || !lua_isnumber(L, -1))
      throw InputError(at, std::string(pair_text) + " (two numbers)", describe_value(L, -3));
    pairs.emplace_back(lua_tonumber(L, -2), lua_tonumber(L, -1));
    lua_pop(L, 3);
  }
  lua_pop(L, 1);
  return pairs;
}

Param gaps_param() {
  return value("gaps", "list of {begin, end}", "{}",
               "holes [begin, end] (m) where no foothold is allowed; the ground inside is a floor "
               "2 m below the lower edge, a touchdown there the failure in_gap");
}

// `terrain` with the holes of the call's `gaps` option (itself when there are none).
std::shared_ptr<const Terrain> with_gaps(Options& options, std::shared_ptr<const Terrain> terrain) {
  std::vector<GapInterval> gaps;
  for (auto [begin, end] : read_pairs(options, "gaps", "{begin, end}"))
    gaps.push_back({begin, end});
  if (gaps.empty()) return terrain;
  return std::make_shared<GappedTerrain>(std::move(terrain), std::move(gaps));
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
       number("max_height", "m", Param::kRequired, "largest step height", Rule::closed(0, 10)),
       gaps_param()},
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
  auto terrain = with_gaps(options, std::make_shared<PolylineTerrain>(
                                        random_step_terrain(seed, length, width, max_height)));
  options.finish();
  push_terrain(L, std::move(terrain));
  return 1;
}

const FunctionSpec& polyline_spec() {
  static const FunctionSpec spec{
      "hop.terrain.polyline",
      "a ground profile through the given points, linear between them (slopes), level beyond the "
      "first and the last; two points at one x make a vertical riser",
      {value("points", "list of {x, h}", Param::kRequired,
             "the corners (m) in non-decreasing x, at most two at one x"),
       gaps_param()},
      CallShape::options,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.polyline{points = {{0, 0}, {1, 0}, {2, 0.1}, {2, 0.05}, {3, 0.05}}}"};
  return spec;
}

int terrain_polyline(lua_State* L) {
  Options options(L, 1, polyline_spec());
  std::vector<TerrainVertex> vertices;
  for (auto [x, h] : read_pairs(options, "points", "{x, h}")) vertices.push_back({x, h});
  if (vertices.empty()) throw InputError("points", "a non-empty list of {x, h}", "{}");
  const std::size_t count = vertices.size();
  auto ground = std::make_shared<PolylineTerrain>(
      PolylineTerrain(std::move(vertices)).made_by({{"kind", "polyline"}, {"points", count}}));
  auto terrain = with_gaps(options, std::move(ground));
  options.finish();
  push_terrain(L, std::move(terrain));
  return 1;
}

// A shape's own options (its parameter table), then gaps=.
template <class Shape>
std::vector<Param> shape_params() {
  std::vector<Param> params = option_params(parameter_table<Shape>());
  params.push_back(gaps_param());
  return params;
}

const FunctionSpec& slope_spec() {
  static const FunctionSpec spec{
      "hop.terrain.slope",
      "level ground at h, then a slope at angle over the horizontal length, then level again at "
      "h + length tan(angle); the contact normal on the slope is perpendicular to it",
      shape_params<SlopeShape>(),
      CallShape::options,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.slope{angle = hop.deg(5), start = 1, length = 3}"};
  return spec;
}

int terrain_slope(lua_State* L) {
  Options options(L, 1, slope_spec());
  SlopeShape shape;
  read_fields(options, parameter_table<SlopeShape>(), shape);
  auto terrain = with_gaps(options, std::make_shared<PolylineTerrain>(slope_terrain(shape)));
  options.finish();
  push_terrain(L, std::move(terrain));
  return 1;
}

const FunctionSpec& stairs_spec() {
  static const FunctionSpec spec{
      "hop.terrain.stairs",
      "a flight of count stairs from start: up, down, or up and then down after a landing; each "
      "riser is a vertical step edge",
      shape_params<StairsShape>(),
      CallShape::options,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.stairs{rise = 0.04, run = 0.4, count = 4, start = 1, "
      "direction = \"up_down\"}"};
  return spec;
}

int terrain_stairs(lua_State* L) {
  Options options(L, 1, stairs_spec());
  StairsShape shape;
  read_fields(options, parameter_table<StairsShape>(), shape);
  auto terrain = with_gaps(options, std::make_shared<PolylineTerrain>(stairs_terrain(shape)));
  options.finish();
  push_terrain(L, std::move(terrain));
  return 1;
}

const FunctionSpec& gaps_spec() {
  static const FunctionSpec spec{
      "hop.terrain.gaps",
      "a terrain with holes where no foothold is allowed: the floor inside a gap lies 2 m below "
      "its lower edge, its edges are step edges to the planner, a touchdown inside is the "
      "failure in_gap",
      {value("gaps", "list of {begin, end}", Param::kRequired,
             "the holes [begin, end] (m), begin < end, apart from each other, each narrower than "
             "the terrain (its profile's span, or length)"),
       terrain_param("0", "the ground to cut the holes in"),
       number("length", "m", "none",
              "the extent [0, length] of the ground; when given, every gap must lie inside it",
              Rule::open_closed(0, 1e6))},
      CallShape::options,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.gaps{gaps = {{1.0, 1.2}, {2.5, 2.8}}, length = 4}"};
  return spec;
}

int terrain_gaps(lua_State* L) {
  Options options(L, 1, gaps_spec());
  std::vector<GapInterval> gaps;
  for (auto [begin, end] : read_pairs(options, "gaps", "{begin, end}"))
    gaps.push_back({begin, end});
  if (gaps.empty()) throw InputError("gaps", "a non-empty list of {begin, end}", "{}");
  if (const std::optional<double> length = options.optional_number("length"))
    for (std::size_t i = 0; i < gaps.size(); ++i)
      if (!(gaps[i].begin >= 0 && gaps[i].end <= *length))
        throw InputError(
            "gaps[" + std::to_string(i + 1) + "]",
            "inside the terrain [0, length = " + format_number(*length) + "] m",
            "{" + format_number(gaps[i].begin) + ", " + format_number(gaps[i].end) + "}");
  auto base = read_terrain_option(options);
  options.finish();
  push_terrain(L, std::make_shared<GappedTerrain>(std::move(base), std::move(gaps)));
  return 1;
}

const FunctionSpec& mixed_spec() {
  static const FunctionSpec spec{
      "hop.terrain.mixed",
      "a random terrain of segments, each level, a step, a slope, a gap or a flight of stairs, "
      "after a level run-up segment; a kind of size 0 is left out; the same seed gives the same "
      "terrain",
      option_params(parameter_table<MixedTerrainShape>()),
      CallShape::options,
      "a hop.Terrain",
      nullptr,
      nullptr,
      "ground = hop.terrain.mixed{seed = 3, length = 12, max_gap = 0.15}"};
  return spec;
}

int terrain_mixed(lua_State* L) {
  Options options(L, 1, mixed_spec());
  MixedTerrainShape shape;
  read_fields(options, parameter_table<MixedTerrainShape>(), shape);
  options.finish();
  push_terrain(L, std::make_shared<GappedTerrain>(mixed_terrain(shape)));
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

const FunctionSpec& gaps_list_spec() {
  static const FunctionSpec spec{"terrain:gaps",
                                 "the terrain's gaps, in increasing x",
                                 {},
                                 CallShape::positional,
                                 "a list of {begin, end} (m), empty when it has none"};
  return spec;
}

int terrain_gap_list(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  Arguments(L, gaps_list_spec(), 2);
  lua_newtable(L);
  if (const std::vector<GapInterval>* gaps = terrain.gaps())
    for (std::size_t i = 0; i < gaps->size(); ++i) {
      lua_createtable(L, 2, 0);
      lua_pushnumber(L, (*gaps)[i].begin);
      lua_rawseti(L, -2, 1);
      lua_pushnumber(L, (*gaps)[i].end);
      lua_rawseti(L, -2, 2);
      lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
    }
  return 1;
}

// ", 2 gaps" (or "" without gaps).
std::string gap_count(const Terrain& terrain) {
  const std::vector<GapInterval>* gaps = terrain.gaps();
  if (!gaps || gaps->empty()) return "";
  return ", " + std::to_string(gaps->size()) + (gaps->size() == 1 ? " gap" : " gaps");
}

int terrain_tostring(lua_State* L) {
  const Terrain& terrain = check_terrain(L, 1);
  double h;
  if (terrain.flat(&h))
    lua_pushstring(L, ("hop.Terrain(flat at " + display_number(h) + " m)").c_str());
  else if (const auto* profile = terrain.profile())
    lua_pushstring(L, ("hop.Terrain(profile of " + std::to_string(profile->size()) + " points" +
                       gap_count(terrain) + ")")
                          .c_str());
  else if (const std::string gaps = gap_count(terrain); !gaps.empty())
    lua_pushstring(L, ("hop.Terrain(" + gaps.substr(2) + ")").c_str());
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
       {"profile", protected_function<terrain_profile>, &profile_spec()},
       {"gaps", protected_function<terrain_gap_list>, &gaps_list_spec()}},
      protected_function<terrain_tostring>);
  lua_newtable(L);
  int terrain = lua_gettop(L);
  set_function(L, terrain, "flat", protected_function<terrain_flat>, flat_spec());
  set_function(L, terrain, "steps", protected_function<terrain_steps>, steps_spec());
  set_function(L, terrain, "from_csv", protected_function<terrain_from_csv>, from_csv_spec());
  set_function(L, terrain, "random_steps", protected_function<terrain_random_steps>,
               random_steps_spec());
  set_function(L, terrain, "polyline", protected_function<terrain_polyline>, polyline_spec());
  set_function(L, terrain, "slope", protected_function<terrain_slope>, slope_spec());
  set_function(L, terrain, "stairs", protected_function<terrain_stairs>, stairs_spec());
  set_function(L, terrain, "gaps", protected_function<terrain_gaps>, gaps_spec());
  set_function(L, terrain, "mixed", protected_function<terrain_mixed>, mixed_spec());
  lua_setfield(L, hop, "terrain");
}

}  // namespace hoplab::lua
