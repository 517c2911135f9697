#include "hoplab/lua/args.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/suggestion.hpp"
#include "value_identity.hpp"

namespace hoplab::lua {
namespace {

constexpr std::size_t kShownString = 40;   // characters of a string shown in a message
constexpr int kInputDepth = 4;             // nesting of tables recorded as inputs
constexpr lua_Integer kInputItems = 1000;  // list items recorded as inputs

std::string type_name(lua_State* L, int index) {
  if (luaL_getmetafield(L, index, "__name") == LUA_TSTRING) {  // raw: runs no user code
    std::string name = lua_tostring(L, -1);
    lua_pop(L, 1);
    return name;
  }
  return luaL_typename(L, index);
}

// The value at `index` as JSON: numbers, strings, booleans and (raw) tables; other values by
// their type name. NaN and infinities become strings (JSON has no such numbers).
nlohmann::json to_json(lua_State* L, int index, int depth = 0) {
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNUMBER: {
      double value = lua_tonumber(L, index);
      if (lua_isinteger(L, index)) return lua_tointeger(L, index);
      return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(format_number(value));
    }
    case LUA_TSTRING:
      return lua_tostring(L, index);
    case LUA_TBOOLEAN:
      return static_cast<bool>(lua_toboolean(L, index));
    case LUA_TTABLE:
      break;
    case LUA_TUSERDATA:  // a planner, a leg, a model: all its parameters, not just its name
      if (nlohmann::json object = object_description(L, index); !object.is_null()) return object;
      return type_name(L, index);
    default:
      return type_name(L, index);
  }
  if (depth >= kInputDepth) return "table";
  const lua_Integer length = static_cast<lua_Integer>(lua_rawlen(L, index));
  nlohmann::json out = length > 0 ? nlohmann::json::array() : nlohmann::json::object();
  if (length > 0) {
    for (lua_Integer i = 1; i <= std::min(length, kInputItems); ++i) {
      lua_rawgeti(L, index, i);
      out.push_back(to_json(L, -1, depth + 1));
      lua_pop(L, 1);
    }
    return out;
  }
  lua_pushnil(L);
  while (lua_next(L, index)) {
    if (lua_type(L, -2) == LUA_TSTRING) out[lua_tostring(L, -2)] = to_json(L, -1, depth + 1);
    lua_pop(L, 1);
  }
  return out;
}

const char* type_word(ParamType type) {
  switch (type) {
    case ParamType::number:
      return "a number";
    case ParamType::integer:
      return "a whole number";
    case ParamType::boolean:
      return "true or false";
    case ParamType::string:
    case ParamType::choice:
      return "a string";
    case ParamType::numbers:
      return "a list of numbers";
    case ParamType::strings:
      return "a list of strings";
    case ParamType::table:
      return "a table of options";
    case ParamType::value:
      return "a value";
  }
  return "a value";
}

// Whether the key at `index` is the name of one of the options read.
bool was_read(lua_State* L, int index, const std::vector<const Param*>& used) {
  if (lua_type(L, index) != LUA_TSTRING) return false;
  std::size_t length = 0;
  const char* key = lua_tolstring(L, index, &length);
  for (const Param* p : used)
    if (p->name.size() == length && p->name.compare(0, length, key, length) == 0) return true;
  return false;
}

}  // namespace

std::string describe_value(lua_State* L, int index) {
  switch (lua_type(L, index)) {
    case LUA_TNUMBER:
      return format_number(lua_tonumber(L, index));
    case LUA_TSTRING: {
      std::string text = lua_tostring(L, index);
      if (text.size() > kShownString) text = text.substr(0, kShownString - 3) + "...";
      return "\"" + text + "\"";
    }
    case LUA_TBOOLEAN:
      return lua_toboolean(L, index) ? "true" : "false";
    case LUA_TNONE:
      return "nothing";
    default:
      return type_name(L, index);
  }
}

double check_number(lua_State* L, int index, const std::string& parameter, const Rule& rule) {
  if (lua_type(L, index) != LUA_TNUMBER)
    throw InputError(parameter, "a number", describe_value(L, index));
  double value = lua_tonumber(L, index);
  rule.check(parameter, value);
  return value;
}

namespace {

// A list's length is where Lua finds a border: {1, 2, nil, 4} may have length 2, and reading to
// it would drop the 4 (issue 27). An entry past the length is a hole, named.
void check_no_holes(lua_State* L, int index, const std::string& parameter, std::size_t length) {
  for (lua_pushnil(L); lua_next(L, index); lua_pop(L, 1)) {
    if (!lua_isinteger(L, -2)) continue;
    const lua_Integer key = lua_tointeger(L, -2);
    if (key > static_cast<lua_Integer>(length)) {
      lua_pop(L, 2);
      throw InputError(parameter, "a list without holes",
                       "nil at [" + std::to_string(length + 1) + "] before an entry at [" +
                           std::to_string(key) + "]");
    }
  }
}

}  // namespace

std::vector<double> check_number_list(lua_State* L, int index, const std::string& parameter,
                                      const Rule& rule, std::size_t count) {
  index = lua_absindex(L, index);
  const std::string wanted =
      count ? "a list of " + std::to_string(count) + " numbers" : "a list of numbers";
  if (!lua_istable(L, index)) throw InputError(parameter, wanted, describe_value(L, index));
  const std::size_t length = lua_rawlen(L, index);
  check_no_holes(L, index, parameter, length);
  if (count && length != count)
    throw InputError(parameter, wanted, "a list of " + std::to_string(length));
  std::vector<double> values(length);
  for (std::size_t i = 0; i < length; ++i) {
    lua_rawgeti(L, index, static_cast<lua_Integer>(i) + 1);
    values[i] = check_number(L, -1, parameter + "[" + std::to_string(i + 1) + "]", rule);
    lua_pop(L, 1);
  }
  return values;
}

namespace {
// "unknown option p.widht; did you mean 'width'? (known: length, width, ...)"; `key` is "" for a
// key that is no string (shown then as `shown`) and for several keys ("unknown options a, b").
[[noreturn]] void unknown_option(const std::string& shown, const std::string& key,
                                 const std::vector<Param>& params, bool several = false) {
  std::string known;
  std::vector<std::string> names;
  for (const Param& p : params) {
    known += (known.empty() ? " " : ", ") + p.name;
    names.push_back(p.name);
  }
  throw InputError(std::string(several ? "unknown options " : "unknown option ") + shown +
                   (key.empty() ? "" : did_you_mean(key, names)) + " (known:" + known + ")");
}

// Unknown keys are reported before any option is read, so a misspelt key is named before the
// "must be given" of the option it was meant to be (issue 24). Table at the top of the stack.
// Several are all named, sorted: "unknown options height, step_width (known: ...)".
void reject_undocumented_keys(lua_State* L, const std::vector<Param>& params,
                              const std::string& prefix) {
  std::vector<std::string> unknown;
  for (lua_pushnil(L); lua_next(L, -2); lua_pop(L, 1)) {
    if (lua_type(L, -2) != LUA_TSTRING) {
      const std::string shown = "[" + describe_value(L, -2) + "]";
      lua_pop(L, 2);
      unknown_option(shown, "", params);
    }
    const std::string key = lua_tostring(L, -2);
    if (std::none_of(params.begin(), params.end(), [&](const Param& p) { return p.name == key; }))
      unknown.push_back(key);
  }
  if (unknown.empty()) return;
  if (unknown.size() == 1) unknown_option(prefix + unknown[0], unknown[0], params);
  std::sort(unknown.begin(), unknown.end());
  std::string shown;
  for (const std::string& key : unknown) shown += (shown.empty() ? "" : ", ") + prefix + key;
  unknown_option(shown, "", params, true);
}
}  // namespace

Options::Options(lua_State* L, int index, const FunctionSpec& spec, bool optional)
    : Options(L, index, spec.params, "", optional) {}

Options::Options(lua_State* L, int index, const std::vector<Param>& params, std::string prefix,
                 bool optional)
    : L_(L), params_(&params), prefix_(std::move(prefix)) {
  used_.reserve(params.size());
  index = lua_absindex(L, index);
  if (lua_istable(L, index)) {
    lua_pushvalue(L, index);
    reject_undocumented_keys(L, params, prefix_);
    table_ = luaL_ref(L, LUA_REGISTRYINDEX);
    return;
  }
  if (optional && lua_isnoneornil(L, index)) return;
  std::string what = prefix_.empty() ? "argument #" + std::to_string(index) : prefix_;
  if (!prefix_.empty()) what.pop_back();  // "thigh." -> "thigh"
  throw InputError(what, "a table of options", describe_value(L, index));
}

Options::~Options() {
  luaL_unref(L_, LUA_REGISTRYINDEX, anchors_);
  luaL_unref(L_, LUA_REGISTRYINDEX, table_);
}

Options::Options(Options&& other) noexcept
    : L_(other.L_),
      table_(other.table_),
      params_(other.params_),
      prefix_(std::move(other.prefix_)),
      used_(std::move(other.used_)),
      anchors_(other.anchors_),
      inputs_(std::move(other.inputs_)) {
  other.anchors_ = other.table_ = LUA_NOREF;
}

const Param& Options::param(const char* key, ParamType type) const {
  for (const Param& p : *params_)
    if (p.name == key) {
      if (type != ParamType::value && p.type != type &&
          !(type == ParamType::string && p.type == ParamType::choice))
        throw std::logic_error("hoplab: option " + name(key) + " is read as " + type_word(type) +
                               " but documented as " + type_word(p.type));
      return p;
    }
  throw std::logic_error("hoplab: option " + name(key) + " is read but not documented");
}

void Options::anchor() {
  if (lua_type(L_, -1) != LUA_TUSERDATA && lua_type(L_, -1) != LUA_TTABLE &&
      lua_type(L_, -1) != LUA_TFUNCTION)
    return;
  if (anchors_ == LUA_NOREF) {
    lua_newtable(L_);
    anchors_ = luaL_ref(L_, LUA_REGISTRYINDEX);
  }
  lua_rawgeti(L_, LUA_REGISTRYINDEX, anchors_);
  lua_pushvalue(L_, -2);
  lua_rawseti(L_, -2, static_cast<lua_Integer>(lua_rawlen(L_, -2)) + 1);
  lua_pop(L_, 1);
}

int Options::push(const char* key) {
  return push_param(param(key, ParamType::value));
}

int Options::push_param(const Param& p) {
  used_.push_back(&p);
  if (table_ == LUA_NOREF) {
    lua_pushnil(L_);
    return LUA_TNIL;
  }
  lua_rawgeti(L_, LUA_REGISTRYINDEX, table_);
  lua_pushlstring(L_, p.name.data(), p.name.size());
  int type = lua_rawget(L_, -2);
  lua_remove(L_, -2);
  if (type != LUA_TNIL) anchor();
  return type;
}

const nlohmann::json& Options::inputs() const {
  if (inputs_) return *inputs_;
  inputs_ = nlohmann::json::object();
  if (table_ == LUA_NOREF) return *inputs_;
  lua_rawgeti(L_, LUA_REGISTRYINDEX, table_);
  for (const Param* p : used_) {
    lua_pushlstring(L_, p->name.data(), p->name.size());
    if (lua_rawget(L_, -2) != LUA_TNIL) (*inputs_)[p->name] = to_json(L_, -1);
    lua_pop(L_, 1);
  }
  lua_pop(L_, 1);
  return *inputs_;
}

bool Options::has(const char* key) {
  int type = push(key);
  lua_pop(L_, 1);
  return type != LUA_TNIL;
}

double Options::checked_number(const Param& p, int index) const {
  return check_number(L_, index, name(p.name.c_str()), p.rule);
}

std::optional<double> Options::optional_number(const char* key) {
  return optional_number_of(param(key, ParamType::number));
}

std::optional<double> Options::optional_number_of(const Param& p) {
  if (push_param(p) == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  double value = checked_number(p, -1);
  lua_pop(L_, 1);
  return value;
}

namespace {
// The error for a required option left out: "l must be given (a number, m), got nil".
[[noreturn]] void missing(const Param& param, const std::string& name) {
  std::string what = param.type == ParamType::value ? param.type_text : type_word(param.type);
  if (!param.unit.empty()) what += ", " + param.unit;
  throw InputError(name, "given (" + what + ")", "nil");
}

// The literal default of `param` as a number, or a logic_error.
double literal_default(const Param& param, const std::string& name) {
  if (param.required()) missing(param, name);
  if (!param.number_default)
    throw std::logic_error("hoplab: option " + name + " has no numeric default");
  return *param.number_default;
}
}  // namespace

double Options::number(const char* key) {
  const Param& p = param(key, ParamType::number);
  auto value = optional_number_of(p);
  if (value) return *value;
  return p.number_default ? *p.number_default : literal_default(p, name(key));
}

std::optional<int> Options::optional_integer(const char* key) {
  const Param& p = param(key, ParamType::integer);
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  double value = checked_number(p, -1);  // the rule bounds it, so the cast is defined
  lua_pop(L_, 1);
  return static_cast<int>(value);
}

int Options::integer(const char* key) {
  const Param& p = param(key, ParamType::integer);
  auto value = optional_integer(key);
  return value ? *value : static_cast<int>(literal_default(p, name(key)));
}

bool Options::boolean(const char* key) {
  const Param& p = param(key, ParamType::boolean);
  int type = push(key);
  if (type == LUA_TNIL) {
    lua_pop(L_, 1);
    if (p.fallback != "true" && p.fallback != "false") literal_default(p, name(key));
    return p.fallback == "true";
  }
  if (type != LUA_TBOOLEAN) throw InputError(name(key), "true or false", describe_value(L_, -1));
  bool value = lua_toboolean(L_, -1);
  lua_pop(L_, 1);
  return value;
}

std::optional<std::string> Options::string(const char* key) {
  param(key, ParamType::string);
  int type = push(key);
  if (type == LUA_TNIL) {
    lua_pop(L_, 1);
    return std::nullopt;
  }
  if (type != LUA_TSTRING) throw InputError(name(key), "a string", describe_value(L_, -1));
  std::string value(lua_tostring(L_, -1), lua_rawlen(L_, -1));
  lua_pop(L_, 1);
  return value;
}

std::string Options::choice(const char* key) {
  const Param& p = param(key, ParamType::choice);
  std::optional<std::string> given = string(key);
  if (!given && p.required()) missing(p, name(key));
  const std::string value = given.value_or(p.fallback);
  std::string rule = "one of";
  for (const std::string& option : p.choices) {
    if (value == option) return value;
    rule += (rule == "one of" ? " \"" : ", \"") + option + "\"";
  }
  throw InputError(name(key), rule, "\"" + value + "\"");
}

std::vector<double> Options::numbers(const char* key) {
  const Param& p = param(key, ParamType::numbers);
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    if (p.required()) missing(p, name(key));
    return {};
  }
  std::vector<double> values = check_number_list(L_, -1, name(key), p.rule, p.count);
  lua_pop(L_, 1);
  return values;
}

std::vector<std::string> Options::strings(const char* key) {
  const Param& p = param(key, ParamType::strings);
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    if (p.required()) missing(p, name(key));
    return {};
  }
  if (!lua_istable(L_, -1))
    throw InputError(name(key), "a list of strings", describe_value(L_, -1));
  std::vector<std::string> values;
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L_, -1));
  check_no_holes(L_, lua_gettop(L_), name(key), static_cast<std::size_t>(count));
  for (lua_Integer i = 1; i <= count; ++i) {
    if (lua_rawgeti(L_, -1, i) != LUA_TSTRING)
      throw InputError(name(key) + "[" + std::to_string(i) + "]", "a string",
                       describe_value(L_, -1));
    values.emplace_back(lua_tostring(L_, -1), lua_rawlen(L_, -1));
    lua_pop(L_, 1);
  }
  lua_pop(L_, 1);
  return values;
}

Options Options::table(const char* key) {
  const Param& p = param(key, ParamType::table);
  int type = push(key);
  if (type == LUA_TNIL && p.required()) missing(p, name(key));
  Options nested(L_, -1, *p.fields, name(key) + ".", true);
  lua_pop(L_, 1);
  return nested;
}

template <typename Read>
void Options::for_each_name(const char* key, const std::vector<std::string>& names,
                            const Read& read) {
  if (push(key) == LUA_TNIL) {
    lua_pop(L_, 1);
    return;
  }
  if (!lua_istable(L_, -1))
    throw InputError(name(key), "a table keyed by name", describe_value(L_, -1));
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  lua_pushnil(L_);
  while (lua_next(L_, -2)) {
    const bool named = lua_type(L_, -2) == LUA_TSTRING;
    const std::string entry = named ? lua_tostring(L_, -2) : "";
    if (!named || std::find(names.begin(), names.end(), entry) == names.end())
      throw InputError(name(key), "keyed by the names " + known,
                       named ? "\"" + entry + "\"" : describe_value(L_, -2));
    read(entry);
    lua_pop(L_, 1);
  }
  lua_pop(L_, 1);
}

std::map<std::string, std::string> Options::strings_by_name(const char* key,
                                                            const std::vector<std::string>& names) {
  std::map<std::string, std::string> out;
  for_each_name(key, names, [&](const std::string& entry) {
    if (lua_type(L_, -1) != LUA_TSTRING)
      throw InputError(name(key) + "." + entry, "a string", describe_value(L_, -1));
    out[entry] = lua_tostring(L_, -1);
  });
  return out;
}

std::map<std::string, std::vector<double>> Options::numbers_by_name(
    const char* key, const std::vector<std::string>& names, const Rule& rule) {
  std::map<std::string, std::vector<double>> out;
  for_each_name(key, names, [&](const std::string& entry) {
    out[entry] = check_number_list(L_, -1, name(key) + "." + entry, rule);
  });
  return out;
}

void Options::finish() {
  if (table_ == LUA_NOREF) return;
  lua_rawgeti(L_, LUA_REGISTRYINDEX, table_);
  lua_pushnil(L_);
  while (lua_next(L_, -2)) {
    lua_pop(L_, 1);  // value; keep the key for lua_next
    if (was_read(L_, -1, used_)) continue;
    std::string key = lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1) : "";
    std::string shown = key.empty() ? "[" + describe_value(L_, -1) + "]" : name(key.c_str());
    lua_pop(L_, 2);
    unknown_option(shown, key, *params_);
  }
  lua_pop(L_, 1);
}

Arguments::Arguments(lua_State* L, const FunctionSpec& spec, int first)
    : L_(L), spec_(spec), first_(first) {
  const int given = lua_gettop(L) - first + 1;
  if (given > static_cast<int>(spec.params.size()))
    throw InputError("arguments", "at most " + std::to_string(spec.params.size()),
                     std::to_string(given));
}

const Param& Arguments::param(int index, ParamType type) const {
  const int i = index - first_;
  if (i < 0 || i >= static_cast<int>(spec_.params.size()) || spec_.params[i].type != type)
    throw std::logic_error("hoplab: argument " + std::to_string(index) + " of " + spec_.name +
                           " is read as " + type_word(type) + " but not documented so");
  return spec_.params[i];
}

double Arguments::number(int index) const {
  const Param& p = param(index, ParamType::number);
  if (lua_isnoneornil(L_, index) && !p.required()) return literal_default(p, p.name);
  return check_number(L_, index, p.name, p.rule);
}

int Arguments::integer(int index) const {
  const Param& p = param(index, ParamType::integer);
  if (lua_isnoneornil(L_, index) && !p.required())
    return static_cast<int>(literal_default(p, p.name));
  return static_cast<int>(check_number(L_, index, p.name, p.rule));
}

std::string Arguments::string(int index) const {
  const Param& p = param(index, ParamType::string);
  if (lua_type(L_, index) != LUA_TSTRING)
    throw InputError(p.name, "a string", describe_value(L_, index));
  return std::string(lua_tostring(L_, index), lua_rawlen(L_, index));
}

std::vector<double> Arguments::numbers(int index) const {
  const Param& p = param(index, ParamType::numbers);
  return check_number_list(L_, index, p.name, p.rule, p.count);
}

std::vector<double> number_or_list(Options& options, const char* key,
                                   std::optional<double> fallback) {
  lua_State* L = options.state();
  const int type = options.push(key);
  std::vector<double> values;
  if (type == LUA_TNIL && fallback) {
    values.push_back(*fallback);
  } else if (type == LUA_TNIL) {
    throw InputError(key, "given (a number or a list of numbers)", "nil");
  } else if (type == LUA_TNUMBER) {
    values.push_back(check_number(L, -1, key));
  } else if (type == LUA_TTABLE) {
    values = check_number_list(L, -1, key);
    if (values.empty()) throw InputError(key, "a non-empty list", "an empty one");
  } else {
    throw InputError(key, "a number or a list of numbers (hop.range(a, b, n))",
                     describe_value(L, -1));
  }
  lua_pop(L, 1);
  return values;
}

}  // namespace hoplab::lua
