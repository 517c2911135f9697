// hop.plot: Traces drawn by gnuplot into PNG or SVG files (core/plot.hpp).
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/view/plot.hpp"

namespace hoplab::lua {
namespace {

// What one series takes: at the top level of hop.plot, or in each entry of series=.
std::vector<Param> series_params() {
  return {
      value("trace", "hop.Trace", Param::kRequired, "the data"),
      text("x", "t", "column on the x axis"),
      value("y", "column | list of columns", Param::kRequired,
            "column(s) on the y axis; a band takes {lower, upper}"),
      choice("kind", "lines", {"lines", "points", "linespoints", "band"}, "how to draw"),
      text("label", "the y column", "legend text"),
      boolean("legend", "true", "show this series in the legend"),
      text("group", "none", "column: one curve per distinct value"),
      text("color", "none", "column: points colored by its value (a heat map of a sweep)"),
      text("where", "none", "column: keep rows where it is nonzero (e.g. \"stable\")"),
  };
}

const std::vector<Param>& series_entry_params() {
  static const std::vector<Param> params = series_params();
  return params;
}

const FunctionSpec& plot_spec() {
  static const FunctionSpec spec = [] {
    FunctionSpec s{
        "hop.plot",
        "draw trace columns with gnuplot into a PNG or SVG file: lines, scatter plots colored "
        "by a column, bands between two columns; axes labelled with units, angles in degrees",
        series_params(),
        CallShape::options,
        "the path written",
        nullptr,
        nullptr,
        "run = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = hop.deg(18.5)}\n"
        "hop.plot{trace = run.trace, x = \"knee_deflection\", y = \"tau_knee\",\n"
        "         where = \"phase\", out = \"knee.png\"}"};
    for (Param& p : s.params)
      if (p.name == "trace" || p.name == "y") p.fallback = "required unless series=";
    const std::vector<Param> figure = {
        value("series", "list of {trace=, x=, y=, ...}", "none",
              "more series, each with the options above"),
        text("out", Param::kRequired, "the image file (.png or .svg)"),
        text("title", "none", "title"),
        text("xlabel", "the x column and unit", "x axis label"),
        text("ylabel", "the y columns and units", "y axis label"),
        numbers("xrange", "", "automatic", "{low, high} of the x axis", Rule::finite(), 2),
        numbers("yrange", "", "automatic", "{low, high} of the y axis", Rule::finite(), 2),
        text("key", "top right",
             "legend: \"top right\", \"top left\", \"bottom right\", \"bottom left\", "
             "\"outside\", \"below\" or \"off\""),
        boolean("degrees", "true", "draw columns in rad in degrees"),
        integer("width", "900", "pixels", Rule::whole(100, 10000)),
        integer("height", "600", "pixels", Rule::whole(100, 10000))};
    s.params.insert(s.params.end(), figure.begin(), figure.end());
    return s;
  }();
  return spec;
}

// A string or a list of strings (y = "y" or y = {"y", "vx"}).
std::vector<std::string> read_names(Options& options, const char* key) {
  lua_State* L = options.state();
  std::vector<std::string> names;
  const int type = options.push(key);
  if (type == LUA_TSTRING) {
    names.emplace_back(lua_tostring(L, -1));
  } else if (type == LUA_TTABLE) {
    const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, -1));
    for (lua_Integer i = 1; i <= count; ++i) {
      if (lua_rawgeti(L, -1, i) != LUA_TSTRING)
        throw InputError(options.prefix() + key + "[" + std::to_string(i) + "]", "a column name",
                         describe_value(L, -1));
      names.emplace_back(lua_tostring(L, -1));
      lua_pop(L, 1);
    }
  } else {
    throw InputError(options.prefix() + key, "a column name or a list of them",
                     describe_value(L, -1));
  }
  lua_pop(L, 1);
  return names;
}

std::optional<std::array<double, 2>> read_range(Options& options, const char* key) {
  std::vector<double> range = options.numbers(key);
  if (range.empty()) return std::nullopt;
  if (!(range[0] < range[1]))
    throw InputError(key, "{low, high} with low < high",
                     "{" + format_number(range[0]) + ", " + format_number(range[1]) + "}");
  return std::array<double, 2>{range[0], range[1]};
}

// The series keys of an options table (the top level, or an entry of series=). The trace stays
// anchored by `options` for the whole call.
PlotSeries read_series(Options& options) {
  lua_State* L = options.state();
  PlotSeries series;
  options.push("trace");
  if (lua_isnil(L, -1)) throw InputError(options.prefix() + "trace", "a trace", "nil");
  series.trace = &check_trace(L, -1, (options.prefix() + "trace").c_str());
  lua_pop(L, 1);
  series.x = options.string("x").value_or("t");
  if (!options.has("y")) throw InputError(options.prefix() + "y", "a column name", "nil");
  series.y = read_names(options, "y");
  series.kind = plot_kind_from_name(options.choice("kind"));
  series.label = options.string("label").value_or("");
  series.legend = options.boolean("legend");
  series.group = options.string("group").value_or("");
  series.color = options.string("color").value_or("");
  series.where = options.string("where").value_or("");
  return series;
}

// series = {{trace=, ...}, ...}: their Options stay alive (anchoring their traces) in `kept`.
void read_series_list(Options& options, PlotSpec& spec, std::vector<Options>& kept) {
  lua_State* L = options.state();
  if (options.push("series") == LUA_TNIL) {
    lua_pop(L, 1);
    return;
  }
  if (!lua_istable(L, -1))
    throw InputError("series", "a list of {trace=, x=, y=, ...}", describe_value(L, -1));
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, -1));
  kept.reserve(static_cast<std::size_t>(count));
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_rawgeti(L, -1, i);
    kept.emplace_back(L, -1, series_entry_params(), "series[" + std::to_string(i) + "].");
    lua_pop(L, 1);
    spec.series.push_back(read_series(kept.back()));
    kept.back().finish();
  }
  lua_pop(L, 1);
}

int plot(lua_State* L) {
  Options options(L, 1, plot_spec());
  PlotSpec spec;
  if (options.has("trace")) spec.series.push_back(read_series(options));
  std::vector<Options> entries;
  read_series_list(options, spec, entries);
  if (spec.series.empty())
    throw InputError("trace", "a trace (or series = {{trace=, ...}, ...})", "nil");
  std::optional<std::string> out = options.string("out");
  if (!out || out->empty()) throw InputError("out", "a file name (.png or .svg)", "nil");
  spec.title = options.string("title").value_or("");
  spec.xlabel = options.string("xlabel").value_or("");
  spec.ylabel = options.string("ylabel").value_or("");
  spec.xrange = read_range(options, "xrange");
  spec.yrange = read_range(options, "yrange");
  spec.key = options.string("key").value_or(spec.key);
  spec.degrees = options.boolean("degrees");
  spec.width = options.integer("width");
  spec.height = options.integer("height");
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
  set_function(L, hop, "plot", protected_function<plot>, plot_spec());
}

}  // namespace hoplab::lua
