// hop.plot: Traces drawn by gnuplot into PNG or SVG files (core/plot.hpp).
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/view/plot.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kFunction = "hop.plot";

// A string or a list of strings (y = "y" or y = {"y", "vx"}).
std::vector<std::string> read_names(Options& options, const char* key) {
  lua_State* L = options.state();
  std::vector<std::string> names;
  int type = options.push(key);
  if (type == LUA_TSTRING) {
    names.emplace_back(lua_tostring(L, -1));
  } else if (type == LUA_TTABLE) {
    lua_Integer count = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= count; ++i) {
      if (lua_geti(L, -1, i) != LUA_TSTRING)
        throw InputError(std::string(key) + "[" + std::to_string(i) + "]", "a column name",
                         describe_value(L, -1));
      names.emplace_back(lua_tostring(L, -1));
      lua_pop(L, 1);
    }
  } else {
    throw InputError(key, "a column name or a list of them", describe_value(L, -1));
  }
  lua_pop(L, 1);
  return names;
}

std::array<double, 2> read_range(Options& options, const char* key) {
  lua_State* L = options.state();
  options.push(key);
  std::vector<double> range = check_number_list(L, -1, key, 2);
  lua_pop(L, 1);
  if (!(range[0] < range[1]))
    throw InputError(key, "{low, high} with low < high",
                     "{" + format_number(range[0]) + ", " + format_number(range[1]) + "}");
  return {range[0], range[1]};
}

bool read_flag(Options& options, const char* key, bool fallback) {
  lua_State* L = options.state();
  int type = options.push(key);
  bool value = fallback;
  if (type == LUA_TBOOLEAN)
    value = lua_toboolean(L, -1);
  else if (type != LUA_TNIL)
    throw InputError(key, "true or false", describe_value(L, -1));
  lua_pop(L, 1);
  return value;
}

// The series keys of an options table (the top level, or an entry of series=).
PlotSeries read_series(Options& options) {
  lua_State* L = options.state();
  PlotSeries series;
  if (options.push("trace") == LUA_TNIL) throw InputError("trace", "a trace", "nil");
  series.trace = &check_trace(L, -1, "trace");
  lua_pop(L, 1);
  series.x = options.string("x").value_or("t");
  if (!options.has("y")) throw InputError("y", "a column name", "nil");
  series.y = read_names(options, "y");
  series.kind = plot_kind_from_name(options.string("kind").value_or("lines"));
  series.label = options.string("label").value_or("");
  series.legend = read_flag(options, "legend", true);
  series.group = options.string("group").value_or("");
  series.color = options.string("color").value_or("");
  series.where = options.string("where").value_or("");
  return series;
}

int plot(lua_State* L) {
  Options options(L, 1);
  PlotSpec spec;
  // Traces stay referenced by the options table (and its series) during the call.
  if (options.has("trace")) spec.series.push_back(read_series(options));
  if (options.push("series") != LUA_TNIL) {
    if (!lua_istable(L, -1))
      throw InputError("series", "a list of {trace=, x=, y=, ...}", describe_value(L, -1));
    lua_Integer count = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= count; ++i) {
      lua_geti(L, -1, i);
      Options entry(L, lua_gettop(L), false, "series[" + std::to_string(i) + "].");
      spec.series.push_back(read_series(entry));
      entry.finish();
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  if (spec.series.empty())
    throw InputError("trace", "a trace (or series = {{trace=, ...}, ...})", "nil");
  std::optional<std::string> out = options.string("out");
  if (!out || out->empty()) throw InputError("out", "a file name (.png or .svg)", "nil");
  spec.title = options.string("title").value_or("");
  spec.xlabel = options.string("xlabel").value_or("");
  spec.ylabel = options.string("ylabel").value_or("");
  if (options.has("xrange")) spec.xrange = read_range(options, "xrange");
  if (options.has("yrange")) spec.yrange = read_range(options, "yrange");
  spec.key = options.string("key").value_or(spec.key);
  spec.degrees = read_flag(options, "degrees", true);
  for (const char* key : {"width", "height"}) {
    double pixels = options.number(key, key[0] == 'w' ? spec.width : spec.height);
    if (pixels != static_cast<int>(pixels) || pixels < 100 || pixels > 10000)
      throw InputError(key, "a whole number of pixels in [100, 10000]", format_number(pixels));
    (key[0] == 'w' ? spec.width : spec.height) = static_cast<int>(pixels);
  }
  options.finish();

  RunContext& context = run_context(L);
  std::string path = context.output_path(*out);
  render_plot(spec, path);
  context.written.push_back(path);
  lua_pushstring(L, path.c_str());
  return 1;
}

}  // namespace

void open_plot(lua_State* L, int hop) {
  set_function(
      L, hop, "plot", protected_function<plot>,
      {"hop.plot{trace=, x=\"t\", y=name|{names}, kind=\"lines\"|\"points\"|\"linespoints\"|"
       "\"band\", label=, group=, color=, where=, legend=true, series={{trace=, x=, y=, ...}}, "
       "out=\"file.png\"|\"file.svg\", title=, xlabel=, ylabel=, xrange=, yrange=, key=\"top "
       "right\", "
       "degrees=true, "
       "width=900, height=600} -> path",
       "draw columns with gnuplot (lines, scatter colored by a column, bands lower..upper); "
       "one curve per value of group=, rows where where= is nonzero; angles in deg"});
}

}  // namespace hoplab::lua
