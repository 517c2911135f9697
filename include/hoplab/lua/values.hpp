#pragma once
// Pushing C++ values as Lua tables: number lists, matrices (nested rows), JSON documents
// (model parameters), and small records of named numbers.
#include <Eigen/Core>
#include <initializer_list>
#include <lua.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace hoplab::lua {

void push_numbers(lua_State* L, const double* values, std::size_t count);
inline void push_numbers(lua_State* L, const std::vector<double>& values) {
  push_numbers(L, values.data(), values.size());
}
// {name = value, ...}
void push_record(lua_State* L, std::initializer_list<std::pair<const char*, double>> fields);
// Set t[name] = value on the table on top of the stack.
void set_number(lua_State* L, const char* name, double value);
void set_integer(lua_State* L, const char* name, long long value);  // counts print as integers
void set_string(lua_State* L, const char* name, const std::string& value);
void set_boolean(lua_State* L, const char* name, bool value);
void push_json(lua_State* L, const nlohmann::json& value);
// A number as the REPL shows it (Lua's "%.14g"): parameters print as given (5.4, not
// 5.3999999999999995).
std::string display_number(double value);

template <typename Derived>
void push_matrix(lua_State* L, const Eigen::MatrixBase<Derived>& matrix) {
  lua_createtable(L, static_cast<int>(matrix.rows()), 0);
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    lua_createtable(L, static_cast<int>(matrix.cols()), 0);
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
      lua_pushnumber(L, matrix(r, c));
      lua_rawseti(L, -2, c + 1);
    }
    lua_rawseti(L, -2, r + 1);
  }
}

}  // namespace hoplab::lua
