// hop.plot: Traces drawn by gnuplot into PNG or SVG files (core/plot.hpp).
#include <algorithm>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/view/plot.hpp"
#include "trace_lock.hpp"

namespace hoplab::lua {
namespace {

// What one series takes: at the top level of hop.plot, or in each entry of series=.
std::vector<Param> series_params() {
  return {
      value("trace", "hop.Trace", Param::kRequired, "the data"),
      text("x", "t", "column on the x axis"),
      value("y", "column | list of columns", Param::kRequired,
            "column(s) on the y axis; a band takes {lower, upper}"),
      choice("kind", "lines", {"lines", "points", "linespoints", "band", "image"},
             "how to draw; an image fills a cell of the (x, y) grid per row (color=, or group= "
             "where color is NaN)"),
      value("label", "string | {[value] = name}", "the y column",
            "legend text; with group=, a table naming each group value ({[0] = \"forward\"})"),
      boolean("legend", "true", "show this series in the legend"),
      text("group", "none", "column: one curve per distinct value"),
      text("color", "none", "column: points colored by its value (a heat map of a sweep)"),
      text("outline", "none", "column (image): outline the cells where it is nonzero"),
      value("where", "column | {column = value, ...} | list of those | function(row)", "every row",
            "rows to draw: where the column is nonzero; where every listed column has its value; "
            "where any table of a list matches; or where function(row) returns true"),
      text("line_color", "the palette's next",
           "curve colour: \"#rrggbb\" or a name (black, blue, "
           "red, green, orange, purple, brown, pink, grey, olive, cyan, magenta, navy)"),
      choice("dash", "solid", {"solid", "dashed", "dotted", "dashdot"},
             "dash style of the curves (after 12 colours, groups take the next dash)"),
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
        text("out", Param::kRequired, "the image file (.png, .svg or .pdf for papers)"),
        text("title", "none", "title"),
        text("xlabel", "the x column and unit", "x axis label"),
        text("ylabel", "the y columns and units", "y axis label"),
        numbers("xrange", "", "automatic", "{low, high} of the x axis", Rule::finite(), 2),
        numbers("yrange", "", "automatic", "{low, high} of the y axis", Rule::finite(), 2),
        choice("key", "below",
               {"below", "outside", "top right", "top left", "bottom right", "bottom left", "off"},
               "where the legend goes: below the plot, right of it, inside a corner, or none"),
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

// label = "text", or {[value] = "name", ...} naming the groups of group=.
void read_label(Options& options, PlotSeries& series) {
  lua_State* L = options.state();
  const std::string key = options.prefix() + "label";
  const int type = options.push("label");
  if (type == LUA_TSTRING) {
    series.label = lua_tostring(L, -1);
  } else if (type == LUA_TTABLE) {
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      if (lua_type(L, -2) != LUA_TNUMBER || lua_type(L, -1) != LUA_TSTRING)
        throw InputError(key, "a table {[group value] = \"name\"}",
                         "an entry " + describe_value(L, -2) + " = " + describe_value(L, -1));
      series.group_names[lua_tonumber(L, -2)] = lua_tostring(L, -1);
      lua_pop(L, 1);
    }
  } else if (type != LUA_TNIL) {
    throw InputError(key, "a string or a table {[group value] = \"name\"}", describe_value(L, -1));
  }
  lua_pop(L, 1);
}

// The conditions {column = value, ...} of the table on top of the stack, as (column, value).
using Conditions = std::vector<std::pair<std::size_t, double>>;
Conditions read_conditions(lua_State* L, const Trace& trace, const std::string& key) {
  if (!lua_istable(L, -1)) throw InputError(key, "a table {column = value}", describe_value(L, -1));
  Conditions conditions;
  lua_pushnil(L);
  while (lua_next(L, -2)) {
    const std::string column = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "";
    auto index = trace.find(column);
    if (!index)
      throw InputError(key, "keyed by columns of the trace",
                       column.empty() ? describe_value(L, -2) : "\"" + column + "\"");
    if (lua_type(L, -1) != LUA_TNUMBER)
      throw InputError(key + "." + column, "a number", describe_value(L, -1));
    conditions.emplace_back(*index, lua_tonumber(L, -1));
    lua_pop(L, 1);
  }
  return conditions;
}

bool matches(const Trace& trace, std::size_t row, const Conditions& conditions) {
  return std::all_of(conditions.begin(), conditions.end(), [&](const auto& condition) {
    return trace.column(condition.first)[row] == condition.second;
  });
}

// Calls the predicate on top of the stack with each row as {name = value}.
void where_function(lua_State* L, const Trace& trace, std::vector<char>& keep,
                    const std::string& key) {
  for (std::size_t row = 0; row < trace.row_count(); ++row) {
    lua_pushvalue(L, -1);
    lua_createtable(L, 0, static_cast<int>(trace.column_count()));
    for (std::size_t c = 0; c < trace.column_count(); ++c) {
      lua_pushnumber(L, trace.column(c)[row]);
      lua_setfield(L, -2, trace.names()[c].c_str());
    }
    lua_call(L, 1, 1);
    if (lua_type(L, -1) != LUA_TBOOLEAN)
      throw InputError(key, "a function returning true or false",
                       describe_value(L, -1) + " at row " + std::to_string(row + 1));
    keep[row] = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
}

// where = "column" | {column = value} | {{...}, {...}} | function(row): the rows to draw.
void read_where(Options& options, PlotSeries& series) {
  lua_State* L = options.state();
  const std::string key = options.prefix() + "where";
  const int type = options.push("where");
  const Trace& trace = *series.trace;
  if (type == LUA_TSTRING) {
    series.where = lua_tostring(L, -1);
  } else if (type == LUA_TFUNCTION) {
    series.keep.assign(trace.row_count(), 0);
    where_function(L, trace, series.keep, key);
  } else if (type == LUA_TTABLE) {
    // {column = value}: every condition holds; a list of those: any of them does.
    std::vector<Conditions> any;
    const auto count = static_cast<lua_Integer>(lua_rawlen(L, -1));
    if (count == 0) any.push_back(read_conditions(L, trace, key));
    for (lua_Integer i = 1; i <= count; ++i) {
      lua_rawgeti(L, -1, i);
      any.push_back(read_conditions(L, trace, key + "[" + std::to_string(i) + "]"));
      lua_pop(L, 1);
    }
    series.keep.assign(trace.row_count(), 0);
    for (std::size_t row = 0; row < trace.row_count(); ++row)
      series.keep[row] = std::any_of(
          any.begin(), any.end(), [&](const Conditions& all) { return matches(trace, row, all); });
  } else if (type != LUA_TNIL) {
    throw InputError(key,
                     "a column name, a table {column = value}, a list of those or a "
                     "function(row)",
                     describe_value(L, -1));
  }
  lua_pop(L, 1);
}

// The series keys of an options table (the top level, or an entry of series=). The trace stays
// anchored by `options` for the whole call, and locked by `locks` from here on: where= runs Lua
// while its rows are counted, and the later series' where= while they are drawn.
PlotSeries read_series(Options& options, std::vector<TraceLock>& locks) {
  lua_State* L = options.state();
  PlotSeries series;
  options.push("trace");
  if (lua_isnil(L, -1)) throw InputError(options.prefix() + "trace", "a trace", "nil");
  series.trace = &check_trace(L, -1, (options.prefix() + "trace").c_str());
  lua_pop(L, 1);
  locks.emplace_back(L, *series.trace);
  series.x = options.string("x").value_or("t");
  if (!options.has("y")) throw InputError(options.prefix() + "y", "a column name", "nil");
  series.y = read_names(options, "y");
  series.kind = plot_kind_from_name(options.choice("kind"));
  read_label(options, series);
  series.legend = options.boolean("legend");
  series.group = options.string("group").value_or("");
  series.color = options.string("color").value_or("");
  series.outline = options.string("outline").value_or("");
  read_where(options, series);
  series.line_color = options.string("line_color").value_or("");
  if (options.has("dash")) series.dash = options.choice("dash");
  return series;
}

// series = {{trace=, ...}, ...}: their Options stay alive (anchoring their traces) in `kept`.
void read_series_list(Options& options, PlotSpec& spec, std::vector<Options>& kept,
                      std::vector<TraceLock>& locks) {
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
    spec.series.push_back(read_series(kept.back(), locks));
    kept.back().finish();
  }
  lua_pop(L, 1);
}

int plot(lua_State* L) {
  Options options(L, 1, plot_spec());
  PlotSpec spec;
  std::vector<TraceLock> locks;
  if (options.has("trace")) spec.series.push_back(read_series(options, locks));
  std::vector<Options> entries;
  read_series_list(options, spec, entries, locks);
  if (spec.series.empty())
    throw InputError("trace", "a trace (or series = {{trace=, ...}, ...})", "nil");
  std::optional<std::string> out = options.string("out");
  if (!out || out->empty()) throw InputError("out", "a file name (.png, .svg or .pdf)", "nil");
  spec.title = options.string("title").value_or("");
  spec.xlabel = options.string("xlabel").value_or("");
  spec.ylabel = options.string("ylabel").value_or("");
  spec.xrange = read_range(options, "xrange");
  spec.yrange = read_range(options, "yrange");
  spec.key = options.choice("key");
  spec.degrees = options.boolean("degrees");
  spec.width = options.integer("width");
  spec.height = options.integer("height");
  options.finish();

  RunContext& context = run_context(L);
  std::string path = context.output_path(*out);
  if (context.writes_files) {
    render_plot(spec, path);
    context.written.push_back(path);
  }
  lua_pushstring(L, path.c_str());
  return 1;
}

}  // namespace

void open_plot(lua_State* L, int hop) {
  set_function(L, hop, "plot", protected_function<plot>, plot_spec());
}

}  // namespace hoplab::lua
