// hop.trace and the Trace class: tr:push, tr:column, tr:columns, tr:row, #tr, tr:csv.
#include <algorithm>
#include <cmath>

#include "bindings.hpp"
#include "hoplab/core/csv.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/lua/values.hpp"
#include "trace_lock.hpp"

namespace hoplab::lua {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string join_names(const Trace& trace) {
  return join(trace.names());
}

// A number that may be NaN or infinite (trace values record what happened).
double trace_value(lua_State* L, int index, const std::string& name) {
  return check_number(L, index, name, Rule::any_number());
}

const FunctionSpec& trace_spec() {
  static const FunctionSpec spec{
      "hop.trace",
      "a new Trace: named columns of equal length, written to CSV with a JSON sidecar",
      {strings("columns", Param::kRequired, "the column names, in order"),
       value("units", "table {name = unit}", "the documented unit of each column",
             "units of some columns (the others keep their documented units)"),
       value("data", "table {name = {numbers}}", "no rows", "whole columns, of equal length"),
       value("parameters", "table", "none", "what made the data, kept in the CSV sidecar")},
      CallShape::options,
      "a hop.Trace",
      nullptr,
      nullptr,
      "tr = hop.trace{columns = {\"t\", \"y\"}, units = {y = \"m\"}}\ntr:push{t = 0, y = 1}"};
  return spec;
}

int trace_new(lua_State* L) {
  Options options(L, 1, trace_spec());
  std::vector<std::string> names = options.strings("columns");
  std::vector<std::string> units;
  const auto given_units = options.strings_by_name("units", names);
  for (const auto& name : names) {
    auto it = given_units.find(name);
    units.push_back(it != given_units.end() ? it->second : unit_of_column(name));
  }
  const bool has_data = options.has("data");
  const auto data = options.numbers_by_name("data", names, Rule::any_number());
  std::vector<std::vector<double>> columns;
  for (const auto& name : names) {
    auto it = data.find(name);
    if (has_data && it == data.end()) throw InputError("data." + name, "a list of numbers", "nil");
    if (has_data) columns.push_back(it->second);
  }
  nlohmann::json parameters;
  if (options.has("parameters")) parameters = options.inputs()["parameters"];
  options.finish();
  Trace trace = has_data
                    ? Trace::from_columns(std::move(names), std::move(columns), std::move(units))
                    : Trace(std::move(names), std::move(units));
  if (!parameters.is_null()) trace.metadata()["parameters"] = parameters;
  push_trace(L, std::move(trace));
  return 1;
}

const FunctionSpec& push_spec() {
  static const FunctionSpec spec{
      "trace:push",
      "append one row: {name = value, ...} with every column, or a list of values in column "
      "order (not both); NaN and infinities are allowed; refused while a call that reads the "
      "trace calls back into Lua (hop.plot's where=, hop.view's run=, a terrain function)",
      {value("row", "table", Param::kRequired, "the row")},
      CallShape::positional,
      "the trace"};
  return spec;
}

int trace_push(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  check_unlocked(trace);
  Arguments(L, push_spec(), 2);
  if (!lua_istable(L, 2))
    throw InputError("row", "a table {name = value, ...} or a list", describe_value(L, 2));
  const std::size_t columns = trace.column_count();
  const std::size_t listed = lua_rawlen(L, 2);
  lua_pushnil(L);
  while (lua_next(L, 2)) {
    lua_pop(L, 1);
    if (listed > 0 && !(lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 1 &&
                        lua_tointeger(L, -1) <= static_cast<lua_Integer>(listed)))
      throw InputError("row", "a list of values or a table of named values, not both",
                       "a mixed table");
    if (listed == 0 && (lua_type(L, -1) != LUA_TSTRING || !trace.find(lua_tostring(L, -1))))
      throw InputError("row", "keyed by the trace's columns (" + join_names(trace) + ")",
                       lua_type(L, -1) == LUA_TSTRING
                           ? "a column \"" + std::string(lua_tostring(L, -1)) + "\""
                           : describe_value(L, -1));
  }
  if (listed > 0 && listed != columns)
    throw InputError("row", std::to_string(columns) + " values", std::to_string(listed));
  std::vector<double> row(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    const std::string& name = trace.names()[c];
    if (listed > 0) {
      lua_rawgeti(L, 2, static_cast<lua_Integer>(c) + 1);
    } else {
      lua_pushstring(L, name.c_str());
      lua_rawget(L, 2);
    }
    if (lua_isnil(L, -1))
      throw InputError("row is missing column \"" + name + "\" (columns: " + join_names(trace) +
                       ")");
    row[c] = trace_value(L, -1, name);
    lua_pop(L, 1);
  }
  trace.push(row);
  lua_settop(L, 1);
  return 1;
}

const FunctionSpec& column_spec() {
  static const FunctionSpec spec{"trace:column",
                                 "the values of one column",
                                 {text("name", Param::kRequired, "the column")},
                                 CallShape::positional,
                                 "a list of numbers"};
  return spec;
}

int trace_column(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  const std::string name = Arguments(L, column_spec(), 2).string(2);
  if (!trace.find(name))
    throw InputError("name", "a column of this trace (" + join_names(trace) + ")",
                     "\"" + name + "\"");
  push_numbers(L, trace.column(name));
  return 1;
}

const FunctionSpec& columns_spec() {
  static const FunctionSpec spec{
      "trace:columns", "the column names in order", {}, CallShape::positional, "a list of strings"};
  return spec;
}

int trace_columns(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  Arguments(L, columns_spec(), 2);
  lua_createtable(L, static_cast<int>(trace.column_count()), 0);
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    lua_pushstring(L, trace.names()[c].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(c) + 1);
  }
  return 1;
}

const FunctionSpec& row_spec() {
  static const FunctionSpec spec{
      "trace:row",
      "one row as {name = value}; counts (hop, phase, stable, ...) are integers",
      {integer("i", Param::kRequired, "the row, from 1 (negative: from the end, -1 the last)",
               Rule::whole(-1e15, 1e15))},
      CallShape::positional,
      "a table {name = value}"};
  return spec;
}

int trace_row(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  const auto rows = static_cast<long long>(trace.row_count());
  const auto given = static_cast<long long>(check_number(L, 2, "i", row_spec().params[0].rule));
  const long long i = given < 0 ? given + rows + 1 : given;  // -1 is the last row
  if (i < 1 || i > rows)
    throw InputError(
        "i", "between 1 and " + std::to_string(rows) + " (or -1 .. -" + std::to_string(rows) + ")",
        std::to_string(given));
  lua_createtable(L, 0, static_cast<int>(trace.column_count()));
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    const double value = trace.column(c)[static_cast<std::size_t>(i - 1)];
    const std::string& name = trace.names()[c];
    if (is_count_column(name) && std::abs(value) < 1e15 && value == std::floor(value))
      lua_pushinteger(L, static_cast<lua_Integer>(value));
    else
      lua_pushnumber(L, value);
    lua_setfield(L, -2, name.c_str());
  }
  return 1;
}

int trace_len(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(check_trace(L, 1, "self").row_count()));
  return 1;
}

const std::vector<Param>& csv_options() {
  static const std::vector<Param> options = {
      value("parameters", "table", "none", "what made the data, added to the sidecar")};
  return options;
}

const FunctionSpec& csv_spec() {
  static const FunctionSpec spec{
      "trace:csv",
      "write PATH (CSV) and PATH.json (units, parameters, what made it, version, command); "
      "relative paths go under --out in batch mode",
      {text("path", Param::kRequired, "the file name"),
       value("options", "table {parameters=}", "none", "parameters = {...} for the sidecar")},
      CallShape::positional,
      "the path written (under MPI only rank 0 writes: on the other ranks the path where rank 0 "
      "writes it, which may not exist yet)",
      nullptr,
      nullptr,
      "tr = hop.trace{columns = {\"t\"}}\ntr:push{0}\n"
      "tr:csv(\"t.csv\", {parameters = {seed = 7}})"};
  return spec;
}

int trace_csv(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  check_unlocked(trace);  // it sets the sidecar's metadata
  const std::string given = Arguments(L, csv_spec(), 2).string(2);
  if (given.empty()) throw InputError("path", "a file name", "\"\"");
  Options options(L, 3, csv_options(), "", true);
  if (options.has("parameters")) trace.metadata()["parameters"] = options.inputs()["parameters"];
  options.finish();
  RunContext& context = run_context(L);
  if (!context.params.empty()) trace.metadata()["script_params"] = context.params;
  std::string path = context.output_path(given);
  if (context.writes_files) {
    write_csv(trace, path, {context.command_line});
    context.written.push_back(path);
  }
  lua_pushstring(L, path.c_str());
  return 1;
}

int trace_tostring(lua_State* L) {
  Trace& trace = check_trace(L, 1, "trace");
  std::string text =
      "hop.Trace(" + std::to_string(trace.row_count()) + " rows: " + join_names(trace) + ")";
  lua_pushstring(L, text.c_str());
  return 1;
}

const FunctionSpec& len_spec() {
  static const FunctionSpec spec{
      "#trace", "the number of rows", {}, CallShape::positional, "an integer"};
  return spec;
}

}  // namespace

Trace& push_trace(lua_State* L, Trace trace) {
  return push_object(L, std::make_unique<Trace>(std::move(trace)), kTraceClass);
}

Trace& check_trace(lua_State* L, int index, const char* parameter) {
  return check_object<Trace>(L, index, kTraceClass, parameter);
}

void open_trace(lua_State* L, int hop) {
  static const ClassSpec trace_class{
      kTraceClass, "a table of named, equal-length number columns; tr:csv(path) writes it"};
  define_class<Trace>(L, trace_class, "trace",
                      {{"push", protected_function<trace_push>, &push_spec()},
                       {"column", protected_function<trace_column>, &column_spec()},
                       {"columns", protected_function<trace_columns>, &columns_spec()},
                       {"row", protected_function<trace_row>, &row_spec()},
                       {"csv", protected_function<trace_csv>, &csv_spec()},
                       {"__len", protected_function<trace_len>, &len_spec()}},
                      protected_function<trace_tostring>);
  set_function(L, hop, "trace", protected_function<trace_new>, trace_spec());
}

}  // namespace hoplab::lua
