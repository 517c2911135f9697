// hop.trace and the Trace class: tr:push, tr:column, tr:columns, tr:row, #tr, tr:csv.
#include <cmath>

#include "hoplab/core/csv.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/lua/values.hpp"

namespace hoplab::lua {
namespace {

// A list of strings at the top of the stack (e.g. columns = {"t", "y"}).
std::vector<std::string> read_string_list(lua_State* L, int index, const char* parameter) {
  index = lua_absindex(L, index);
  if (!lua_istable(L, index))
    throw InputError(parameter, "a list of strings", describe_value(L, index));
  std::vector<std::string> names;
  lua_Integer count = luaL_len(L, index);
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_geti(L, index, i);
    if (lua_type(L, -1) != LUA_TSTRING)
      throw InputError(std::string(parameter) + "[" + std::to_string(i) + "]", "a string",
                       describe_value(L, -1));
    names.emplace_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  return names;
}

std::string join_names(const Trace& trace) {
  std::string text;
  for (const auto& name : trace.names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// A number that may be NaN or infinite (trace values record what happened).
double trace_value(lua_State* L, int index, const std::string& name) {
  if (lua_type(L, index) != LUA_TNUMBER)
    throw InputError(name, "a number", describe_value(L, index));
  return lua_tonumber(L, index);
}

int trace_new(lua_State* L) {
  Options options(L, 1);
  if (options.push("columns") == LUA_TNIL) throw InputError("columns", "a list of strings", "nil");
  std::vector<std::string> names = read_string_list(L, -1, "columns");
  lua_pop(L, 1);
  std::vector<std::string> units;
  if (options.push("units") != LUA_TNIL) {
    for (const auto& name : names) {
      lua_getfield(L, -1, name.c_str());
      units.push_back(lua_isstring(L, -1) ? lua_tostring(L, -1) : "");
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  std::vector<std::vector<double>> data;
  bool has_data = options.push("data") != LUA_TNIL;
  if (has_data) {
    if (!lua_istable(L, -1)) throw InputError("data", "a table of columns", describe_value(L, -1));
    for (const auto& name : names) {
      std::string parameter = "data." + name;
      if (lua_getfield(L, -1, name.c_str()) != LUA_TTABLE)
        throw InputError(parameter, "a list of numbers", describe_value(L, -1));
      std::vector<double> column;
      lua_Integer count = luaL_len(L, -1);
      for (lua_Integer i = 1; i <= count; ++i) {
        lua_geti(L, -1, i);
        column.push_back(trace_value(L, -1, parameter + "[" + std::to_string(i) + "]"));
        lua_pop(L, 1);
      }
      data.push_back(std::move(column));
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  options.finish();
  if (has_data)
    push_trace(L, Trace::from_columns(std::move(names), std::move(data), std::move(units)));
  else
    push_trace(L, Trace(std::move(names), std::move(units)));
  return 1;
}

int trace_push(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  if (!lua_istable(L, 2))
    throw InputError("row", "a table {name = value, ...} or a list", describe_value(L, 2));
  std::vector<double> row(trace.column_count());
  bool positional = luaL_len(L, 2) > 0;
  for (std::size_t c = 0; c < row.size(); ++c) {
    const std::string& name = trace.names()[c];
    if (positional)
      lua_geti(L, 2, static_cast<lua_Integer>(c) + 1);
    else
      lua_getfield(L, 2, name.c_str());
    if (lua_isnil(L, -1))
      throw InputError("row is missing column \"" + name + "\" (columns: " + join_names(trace) +
                       ")");
    row[c] = trace_value(L, -1, name);
    lua_pop(L, 1);
  }
  if (positional && luaL_len(L, 2) != static_cast<lua_Integer>(row.size()))
    throw InputError("row", std::to_string(row.size()) + " values", std::to_string(luaL_len(L, 2)));
  trace.push(row);
  lua_settop(L, 1);
  return 1;
}

int trace_column(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  if (lua_type(L, 2) != LUA_TSTRING) throw InputError("name", "a string", describe_value(L, 2));
  push_numbers(L, trace.column(lua_tostring(L, 2)));
  return 1;
}

int trace_columns(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  lua_createtable(L, static_cast<int>(trace.column_count()), 0);
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    lua_pushstring(L, trace.names()[c].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(c) + 1);
  }
  return 1;
}

int trace_row(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  lua_Integer rows = static_cast<lua_Integer>(trace.row_count());
  lua_Integer i = luaL_checkinteger(L, 2);
  if (i < 0) i += rows + 1;  // -1 is the last row
  if (i < 1 || i > rows)
    throw InputError("i", "between 1 and " + std::to_string(rows) + " (or -1)",
                     std::to_string(luaL_checkinteger(L, 2)));
  lua_createtable(L, 0, static_cast<int>(trace.column_count()));
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    lua_pushnumber(L, trace.column(c)[static_cast<std::size_t>(i - 1)]);
    lua_setfield(L, -2, trace.names()[c].c_str());
  }
  return 1;
}

int trace_len(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(check_trace(L, 1, "self").row_count()));
  return 1;
}

int trace_csv(lua_State* L) {
  Trace& trace = check_trace(L, 1, "self");
  if (lua_type(L, 2) != LUA_TSTRING || lua_rawlen(L, 2) == 0)
    throw InputError("path", "a file name", describe_value(L, 2));
  RunContext& context = run_context(L);
  std::string path = context.output_path(lua_tostring(L, 2));
  write_csv(trace, path, {context.command_line});
  context.written.push_back(path);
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

}  // namespace

Trace& push_trace(lua_State* L, Trace trace) {
  return push_object(L, std::make_unique<Trace>(std::move(trace)), kTraceClass);
}

Trace& check_trace(lua_State* L, int index, const char* parameter) {
  return check_object<Trace>(L, index, kTraceClass, parameter);
}

void open_trace(lua_State* L, int hop) {
  define_class<Trace>(
      L, kTraceClass, "trace",
      {"hop.Trace", "a table of named, equal-length number columns; tr:csv(path) writes it"},
      {
          {"push",
           protected_function<trace_push>,
           {"tr:push{name = value, ...} or tr:push{v1, v2, ...}",
            "append one row (every column; NaN allowed)"}},
          {"column",
           protected_function<trace_column>,
           {"tr:column(name) -> {numbers}", "the values of one column"}},
          {"columns",
           protected_function<trace_columns>,
           {"tr:columns() -> {names}", "the column names in order"}},
          {"row",
           protected_function<trace_row>,
           {"tr:row(i) -> {name = value}", "one row (i = -1 for the last)"}},
          {"csv",
           protected_function<trace_csv>,
           {"tr:csv(path) -> path",
            "write CSV and PATH.json (units, parameters, version, command); relative paths go "
            "under --out in batch mode"}},
          {"__len", protected_function<trace_len>, {"#tr", "number of rows"}},
      },
      protected_function<trace_tostring>);
  set_function(L, hop, "trace", protected_function<trace_new>,
               {"hop.trace{columns = {names}, units = {name = unit}, data = {name = {values}}}",
                "a new Trace (units default to the documented column units)"});
}

}  // namespace hoplab::lua
