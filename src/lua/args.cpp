#include "hoplab/lua/args.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab::lua {

std::string describe_value(lua_State* L, int index) {
  switch (lua_type(L, index)) {
    case LUA_TNUMBER:
      return format_number(lua_tonumber(L, index));
    case LUA_TSTRING:
      return "\"" + std::string(lua_tostring(L, index)) + "\"";
    case LUA_TBOOLEAN:
      return lua_toboolean(L, index) ? "true" : "false";
    case LUA_TNONE:
      return "nothing";
    default:
      return luaL_typename(L, index);
  }
}

double check_number(lua_State* L, int index, const char* parameter) {
  if (lua_type(L, index) != LUA_TNUMBER)
    throw InputError(parameter, "a number", describe_value(L, index));
  double value = lua_tonumber(L, index);
  if (!std::isfinite(value)) throw InputError(parameter, "finite", format_number(value));
  return value;
}

std::vector<double> check_number_list(lua_State* L, int index, const char* parameter,
                                      std::size_t count) {
  index = lua_absindex(L, index);
  std::string rule = "a list of " + std::to_string(count) + " numbers";
  if (!lua_istable(L, index) || lua_rawlen(L, index) != count)
    throw InputError(parameter, rule,
                     lua_istable(L, index) ? "a list of " + std::to_string(lua_rawlen(L, index))
                                           : describe_value(L, index));
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i) {
    lua_rawgeti(L, index, static_cast<lua_Integer>(i) + 1);
    std::string element = std::string(parameter) + "[" + std::to_string(i + 1) + "]";
    values[i] = check_number(L, -1, element.c_str());
    lua_pop(L, 1);
  }
  return values;
}

Options::Options(lua_State* L, int index, bool optional, std::string prefix)
    : L_(L), index_(lua_absindex(L, index)), prefix_(std::move(prefix)) {
  if (lua_istable(L, index_)) return;
  if (optional && lua_isnoneornil(L, index_)) {
    index_ = 0;
    return;
  }
  std::string what = prefix_.empty() ? "argument #" + std::to_string(index) : prefix_;
  if (!prefix_.empty()) what.pop_back();  // "thigh." -> "thigh"
  throw InputError(what, "a table of options", describe_value(L, index_));
}

int Options::push(const char* key) {
  used_.emplace_back(key);
  if (index_ == 0) {
    lua_pushnil(L_);
    return LUA_TNIL;
  }
  return lua_getfield(L_, index_, key);
}

bool Options::has(const char* key) {
  int type = push(key);
  lua_pop(L_, 1);
  return type != LUA_TNIL;
}

std::optional<double> Options::number(const char* key) {
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  double value = check_number(L_, -1, (prefix_ + key).c_str());
  lua_pop(L_, 1);
  return value;
}

double Options::number(const char* key, double fallback) {
  return number(key).value_or(fallback);
}

double Options::required_number(const char* key) {
  auto value = number(key);
  if (!value) throw InputError(prefix_ + key, "given (a number)", "nil");
  return *value;
}

std::optional<std::string> Options::string(const char* key) {
  int type = push(key);
  if (type == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  if (type != LUA_TSTRING) throw InputError(prefix_ + key, "a string", describe_value(L_, -1));
  std::string value = lua_tostring(L_, -1);
  lua_pop(L_, 1);
  return value;
}

std::string Options::choice(const char* key, const std::string& fallback,
                            std::initializer_list<const char*> allowed) {
  std::string value = string(key).value_or(fallback);
  std::string rule = "one of";
  for (const char* option : allowed) {
    if (value == option) return value;
    rule += std::string(rule.back() == 'f' ? " \"" : ", \"") + option + "\"";
  }
  throw InputError(prefix_ + key, rule, "\"" + value + "\"");
}

void Options::finish() {
  if (index_ == 0) return;
  lua_pushnil(L_);
  while (lua_next(L_, index_)) {
    lua_pop(L_, 1);  // value; keep the key for lua_next
    std::string key = lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1) : "";
    if (key.empty() || std::find(used_.begin(), used_.end(), key) == used_.end()) {
      std::string known;
      for (const auto& name : used_)
        if (known.find(" " + name + ",") == std::string::npos) known += " " + name + ",";
      if (!known.empty()) known.pop_back();
      std::string shown = key.empty() ? describe_value(L_, -1) : prefix_ + key;
      lua_pop(L_, 1);
      throw InputError("unknown option " + shown + " (known:" + known + ")");
    }
  }
}

}  // namespace hoplab::lua
