#pragma once
// Argument reading for bindings. Every check throws InputError whose message names the function,
// the parameter, the rule and the value ("hop.slip: k must be a number, got string"); the
// binding wrapper turns it into a Lua error at the caller's line.
#include <initializer_list>
#include <lua.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hoplab::lua {

// "nil", "-5", "\"abc\"", "table", ... : the value as an error message shows it.
std::string describe_value(lua_State* L, int index);

// A finite number at stack `index` (a positional argument).
double check_number(lua_State* L, int index, const char* parameter);

// A list of exactly `count` finite numbers at stack `index` ({x, y} or q = {...}).
std::vector<double> check_number_list(lua_State* L, int index, const char* parameter,
                                      std::size_t count);

// An options table argument: hop.slip{m=5.4, k=4000}. Reading marks keys as used; finish()
// rejects keys nobody read, so a typo (kk=4000) is an error, not a silently ignored option.
class Options {
 public:
  // `index` must hold a table, or nil/none when `optional` (then every read gives its default).
  // Errors name keys as `prefix` + key ("thigh." + "mass") for nested option tables.
  Options(lua_State* L, int index, bool optional = false, std::string prefix = "");

  bool has(const char* key);
  // Numbers must be finite.
  std::optional<double> number(const char* key);
  double number(const char* key, double fallback);
  double required_number(const char* key);
  std::optional<std::string> string(const char* key);
  std::string choice(const char* key, const std::string& fallback,
                     std::initializer_list<const char*> allowed);
  // Pushes the raw field onto the stack and returns its Lua type (marks it used).
  int push(const char* key);
  // Throws on keys that were never read.
  void finish();

  int index() const { return index_; }
  lua_State* state() const { return L_; }

 private:
  lua_State* L_;
  int index_;  // 0 for an absent optional table
  std::string prefix_;
  std::vector<std::string> used_;
};

}  // namespace hoplab::lua
