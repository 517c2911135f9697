#pragma once
// Argument reading for bindings, driven by the function's spec (spec.hpp): each read checks the
// value against the declared type and rule, and errors name the parameter, the rule and the
// value ("k must be > 0, got -5"; the binding boundary adds the function's name). Reading an
// option that the spec does not declare is a programming error (std::logic_error), so help()
// always lists every option a function reads.
#include <lua.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/lua/spec.hpp"

namespace hoplab::lua {

// "nil", "-5", "\"abc\"", "table", "hop.Trace", ... : the value as an error message shows it.
std::string describe_value(lua_State* L, int index);

// An options table argument: hop.slip{m=5.4, k=4000}. Fields are read raw (no metamethod of the
// table runs), every object read stays anchored until the Options is destroyed (so user code
// run by the call cannot collect it), and finish() rejects keys nobody read, so a typo (kk=4000)
// is an error, not a silently ignored option.
class Options {
 public:
  // `index` must hold a table, or nil/none when `optional` (then every read gives its
  // default). Nested option tables name their keys `prefix` + key ("thigh." + "mass").
  Options(lua_State* L, int index, const FunctionSpec& spec, bool optional = false);
  Options(lua_State* L, int index, const std::vector<Param>& params, std::string prefix,
          bool optional = false);
  ~Options();
  Options(Options&& other) noexcept;
  Options(const Options&) = delete;
  Options& operator=(const Options&) = delete;
  Options& operator=(Options&&) = delete;

  bool has(const char* key);
  // Absent: the spec's default when it is a number (or true/false, or a string for choice),
  // an error when the option is required; a non-literal default is a logic_error (read those
  // through the optional_ readers).
  double number(const char* key);
  std::optional<double> optional_number(const char* key);
  int integer(const char* key);
  std::optional<int> optional_integer(const char* key);
  bool boolean(const char* key);
  std::optional<std::string> string(const char* key);
  std::string choice(const char* key);
  std::vector<double> numbers(const char* key);
  std::vector<std::string> strings(const char* key);
  // The nested options table `key` (absent and optional: an empty one).
  Options table(const char* key);
  // A table {name = string} or {name = {numbers}} whose names must be among `names` (hop.trace's
  // units and data); absent: empty.
  std::map<std::string, std::string> strings_by_name(const char* key,
                                                     const std::vector<std::string>& names);
  std::map<std::string, std::vector<double>> numbers_by_name(const char* key,
                                                             const std::vector<std::string>& names,
                                                             const Rule& rule);
  // Pushes the raw field (anchored) and returns its Lua type.
  int push(const char* key);
  // Throws on keys that were never read.
  void finish();

  // What the call was given, by key (numbers, strings, lists, nested tables; other values by
  // their description), for the sidecars of the files the call makes. Read from the table at
  // the first call and kept (so a call that records its inputs asks before it runs user code);
  // calls that record nothing pay nothing.
  const nlohmann::json& inputs() const;
  lua_State* state() const { return L_; }
  const std::string& prefix() const { return prefix_; }

 private:
  const Param& param(const char* key, ParamType type) const;
  // Pushes the raw field of `p` (anchored) and returns its Lua type.
  int push_param(const Param& p);
  std::optional<double> optional_number_of(const Param& p);
  std::string name(const char* key) const { return prefix_ + key; }
  void anchor();  // keeps the value on top of the stack alive while this Options lives
  // Calls read(name) for each entry of the table `key` (pushed, value on top of the stack).
  template <typename Read>
  void for_each_name(const char* key, const std::vector<std::string>& names, const Read& read);
  double checked_number(const Param& param, int index) const;

  lua_State* L_;
  int table_ = LUA_NOREF;  // registry reference of the options table (none when absent)
  const std::vector<Param>* params_;
  std::string prefix_;
  std::vector<const Param*> used_;  // the options read (their params live in the spec)
  int anchors_ = LUA_NOREF;         // registry reference of the anchor table
  mutable std::optional<nlohmann::json> inputs_;
};

// Positional arguments f(a, b, ...) of a spec with CallShape::positional; argument i (1-based
// in Lua, after `first - 1` leading ones such as self) is spec.params[i - first].
class Arguments {
 public:
  Arguments(lua_State* L, const FunctionSpec& spec, int first = 1);
  double number(int index) const;
  int integer(int index) const;
  std::string string(int index) const;
  std::vector<double> numbers(int index) const;

 private:
  const Param& param(int index, ParamType type) const;
  lua_State* L_;
  const FunctionSpec& spec_;
  int first_;
};

// A number at stack `index` checked against `rule` (error names `parameter`).
double check_number(lua_State* L, int index, const std::string& parameter,
                    const Rule& rule = Rule::finite());
// A list of numbers at `index`, each checked against `rule`; exactly `count` when count > 0.
std::vector<double> check_number_list(lua_State* L, int index, const std::string& parameter,
                                      const Rule& rule = Rule::finite(), std::size_t count = 0);
// Option `key` as a number or a non-empty list of numbers (the axes of a study); `fallback`
// when absent, else an error naming the key.
std::vector<double> number_or_list(Options& options, const char* key,
                                   std::optional<double> fallback = std::nullopt);

}  // namespace hoplab::lua
