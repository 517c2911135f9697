#include "value_identity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include "bindings.hpp"
#include "function_code.hpp"
#include "hoplab/analysis/model_identity.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "model_binding.hpp"

namespace hoplab::lua {
namespace {

constexpr int kDepth = 8;
// The standard libraries' tables in package.loaded ("_G" is the globals).
constexpr const char* kLibraries[] = {"_G",     "coroutine", "table", "io",    "os",
                                      "string", "math",      "utf8",  "debug", "package"};
constexpr const char* kBaseFunctions[] = {
    "assert",         "error",        "getmetatable", "ipairs",   "next",   "pairs",
    "pcall",          "print",        "rawequal",     "rawget",   "rawlen", "rawset",
    "select",         "setmetatable", "tonumber",     "tostring", "type",   "xpcall",
    "collectgarbage", "require",      "load",         "loadfile", "dofile", "warn"};

// A number as JSON: a whole one as an integer, whether Lua holds it as one or as a float (0 and
// 0.0, as --set gives them, are one value to every computation here); NaN and the infinities as
// text.
nlohmann::json number_identity(lua_State* L, int index) {
  if (lua_isinteger(L, index)) return static_cast<std::int64_t>(lua_tointeger(L, index));
  const double x = lua_tonumber(L, index);
  if (x == std::floor(x) && std::abs(x) < 9.2e18 && !(x == 0 && std::signbit(x)))
    return static_cast<std::int64_t>(x);
  if (std::isfinite(x)) return x;
  return {{"number", std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf"}};
}

nlohmann::json trace_identity(const Trace& trace) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::size_t c = 0; c < trace.column_count(); ++c)
    for (double v : trace.column(c)) {
      unsigned char bytes[sizeof v];
      std::memcpy(bytes, &v, sizeof v);
      for (unsigned char b : bytes) hash = (hash ^ b) * 0x100000001b3ull;
    }
  return {{"columns", trace.names()}, {"rows", trace.row_count()}, {"values", hash}};
}

// The parameters of the hoplab object at `index`; null for a userdata that is none.
nlohmann::json object_parameters(lua_State* L, int index) {
  if (const ModelObject* object = test_object<ModelObject>(L, index))
    return model_identity(*object->model);
  if (const LegSim* sim = test_object<LegSim>(L, index))
    return {{"parameters", to_json(sim->params())}};
  if (const LegParams* leg = test_object<LegParams>(L, index))
    return {{"parameters", to_json(*leg)}};
  if (const auto* terrain = test_object<std::shared_ptr<const Terrain>>(L, index))
    return {{"terrain", terrain_identity(**terrain)}};
  if (const Trace* trace = test_object<Trace>(L, index)) return {{"trace", trace_identity(*trace)}};
  if (const DeadbeatPlanner* planner = test_object<DeadbeatPlanner>(L, index))
    return {{"planner", to_json(planner->options())}, {"model", model_identity(planner->model())}};
  return nullptr;
}

}  // namespace

nlohmann::json object_description(lua_State* L, int index) {
  // A terrain by its profile, or as a Lua function: the function's identity would follow its
  // upvalues and globals, which may hold this object again.
  nlohmann::json out;
  if (const auto* terrain = test_object<std::shared_ptr<const Terrain>>(L, index)) {
    double height = 0;
    if ((*terrain)->flat(&height) || (*terrain)->profile())
      out = {{"terrain", terrain_identity(**terrain)}};
    else
      out = {{"terrain", "a Lua function h(x)"}};
  } else {
    out = object_parameters(L, index);
  }
  if (out.is_null()) return out;
  if (const auto* terrain = test_object<std::shared_ptr<const Terrain>>(L, index))
    if (nlohmann::json origin = (*terrain)->origin(); !origin.is_null()) out["origin"] = origin;
  if (luaL_getmetafield(L, index, "__name") == LUA_TSTRING) {
    out["object"] = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  return out;
}

namespace {

class Identity {
 public:
  explicit Identity(lua_State* L) : L_(L) {}

  nlohmann::json of(int index, int depth) {
    index = lua_absindex(L_, index);
    luaL_checkstack(L_, 8, "hoplab value identity");
    switch (lua_type(L_, index)) {
      case LUA_TNUMBER:
        return number_identity(L_, index);
      case LUA_TSTRING:
        return std::string(lua_tostring(L_, index), lua_rawlen(L_, index));
      case LUA_TBOOLEAN:
        return static_cast<bool>(lua_toboolean(L_, index));
      case LUA_TNIL:
        return nullptr;
      default:
        break;
    }
    if (depth >= kDepth) return unverified("nested deeper than " + std::to_string(kDepth));
    if (!seen_.insert(lua_topointer(L_, index)).second) return "(seen before)";
    if (lua_istable(L_, index)) return table(index, depth);
    if (lua_iscfunction(L_, index)) return c_function(index, depth);
    if (lua_isfunction(L_, index)) return lua_function(index, depth);
    if (lua_type(L_, index) == LUA_TUSERDATA) return object(index, depth);
    return unverified(std::string("a ") + luaL_typename(L_, index));
  }

 private:
  // The entries keyed by their keys' text (a number key [1], another key by its identity),
  // followed in that order, so which of two paths to one value is named "seen before" does not
  // depend on Lua's hash order (only keys that are tables or functions come in that order); then
  // its metatable as "(metatable)".
  nlohmann::json table(int index, int depth) {
    if (const std::string library = library_name(index); !library.empty())
      return {{"library", library}};
    std::vector<std::pair<std::string, int>> keys;  // the key's text, its slot in `slots`
    lua_newtable(L_);
    const int slots = lua_gettop(L_);
    for (lua_pushnil(L_); lua_next(L_, index);) {
      lua_pop(L_, 1);
      const int type = lua_type(L_, -1);
      keys.emplace_back(type == LUA_TSTRING ? std::string(lua_tostring(L_, -1), lua_rawlen(L_, -1))
                        : type == LUA_TNUMBER  ? "[" + number_identity(L_, -1).dump() + "]"
                        : type == LUA_TBOOLEAN ? (lua_toboolean(L_, -1) ? "[true]" : "[false]")
                                               : std::string(),
                        static_cast<int>(keys.size()) + 1);
      lua_pushvalue(L_, -1);
      lua_rawseti(L_, slots, keys.back().second);
    }
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [text, slot] : keys) {
      lua_rawgeti(L_, slots, slot);
      const std::string key = text.empty() ? "[" + of(-1, depth + 1).dump() + "]" : text;
      lua_rawget(L_, index);
      out[key] = of(-1, depth + 1);
      lua_pop(L_, 1);
    }
    lua_pop(L_, 1);
    if (lua_getmetatable(L_, index)) {  // what it inherits (__index) and how it behaves
      out["(metatable)"] = of(-1, depth + 1);
      lua_pop(L_, 1);
    }
    return out;
  }

  // "math", "hop", "_G": a standard library table, or hoplab's own; "" for another table (a
  // module of the user's, which require also keeps in package.loaded, is compared as a table).
  std::string library_name(int index) {
    push_hop_table(L_);
    const bool hop = lua_rawequal(L_, -1, index);
    lua_pop(L_, 1);
    if (hop) return "hop";
    for (const char* name : kLibraries) {
      push_library(name);
      const bool same = lua_rawequal(L_, -1, index);
      lua_pop(L_, 1);
      if (same) return name;
    }
    return "";
  }

  void push_library(const char* name) {
    luaL_getsubtable(L_, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    lua_getfield(L_, -1, name);
    lua_remove(L_, -2);
  }

  // A hoplab function by its name, a standard library's by its table and key ("string.format");
  // another C function (a coroutine.wrap) cannot be compared.
  nlohmann::json c_function(int index, int depth) {
    const Registered registered = find_registered(L_, index);
    if (!registered.name.empty()) return {{"c_function", registered.name}};
    std::string name;
    for (const char* library : kLibraries) {
      if (std::strcmp(library, "_G") == 0) continue;  // the user's globals: not a library's
      push_library(library);
      const int table = lua_gettop(L_);
      if (lua_istable(L_, table))
        for (lua_pushnil(L_); name.empty() && lua_next(L_, table); lua_pop(L_, 1))
          if (lua_type(L_, -2) == LUA_TSTRING && lua_rawequal(L_, -1, index))
            name = std::string(library) + "." + lua_tostring(L_, -2);
      lua_settop(L_, table - 1);
      if (!name.empty()) break;
    }
    if (name.empty()) {  // print, pairs, ...: the base library's, unless a script set them
      lua_rawgeti(L_, LUA_REGISTRYINDEX, LUA_RIDX_GLOBALS);
      for (const char* base : kBaseFunctions) {
        lua_getfield(L_, -1, base);
        if (lua_rawequal(L_, -1, index)) name = base;
        lua_pop(L_, 1);
      }
      lua_pop(L_, 1);
    }
    if (name.empty()) return unverified("a C function");
    nlohmann::json out = {{"c_function", name}};
    if (lua_getupvalue(L_, index, 1)) {  // a C closure's values (none for the libraries')
      lua_pop(L_, 1);
      out["upvalues"] = upvalues(index, depth);
    }
    return out;
  }

  nlohmann::json lua_function(int index, int depth) {
    const FunctionCode code = function_code(L_, index);
    nlohmann::json out = {{"code", code.hash}, {"upvalues", upvalues(index, depth)}};
    // _ENV as a value, or _G[name]: globals whose names are computed as the function runs.
    if (!code.globals_complete ||
        std::find(code.globals.begin(), code.globals.end(), "_G") != code.globals.end())
      out["globals_unread"] = unverified("a function that reads globals by computed names");
    nlohmann::json globals = nlohmann::json::object();
    for (int i = 1; const char* name = lua_getupvalue(L_, index, i); ++i) {
      if (std::strcmp(name, "_ENV") == 0 && lua_istable(L_, -1)) {
        for (const std::string& global : code.globals) {
          lua_pushlstring(L_, global.data(), global.size());
          lua_rawget(L_, -2);
          globals[global] = of(-1, depth + 1);
          lua_pop(L_, 1);
        }
      }
      lua_pop(L_, 1);
    }
    if (!code.globals.empty()) out["globals"] = globals;
    return out;
  }

  // By name ("#2" for a C closure's nameless ones); _ENV, the globals, is left to the globals
  // the function reads.
  nlohmann::json upvalues(int index, int depth) {
    nlohmann::json out = nlohmann::json::object();
    for (int i = 1; const char* name = lua_getupvalue(L_, index, i); ++i) {
      std::string key = *name ? name : "#" + std::to_string(i);
      if (out.contains(key)) key += "#" + std::to_string(i);
      lua_rawgeti(L_, LUA_REGISTRYINDEX, LUA_RIDX_GLOBALS);
      const bool globals = key == "_ENV" && lua_rawequal(L_, -1, -2);
      lua_pop(L_, 1);
      out[key] = globals ? nlohmann::json("(the globals)") : of(-1, depth + 1);
      lua_pop(L_, 1);
    }
    return out;
  }

  nlohmann::json object(int index, int depth) {
    nlohmann::json out = object_parameters(L_, index);
    if (out.is_null()) {
      const ClassSpec* spec = find_class(L_, index);
      return unverified(spec ? std::string("a ") + spec->name + " hoplab cannot compare"
                             : "a userdata that is no hoplab object");
    }
    out["class"] = describe_value(L_, index);
    if (lua_getiuservalue(L_, index, 1) != LUA_TNONE) out["attached"] = of(-1, depth + 1);
    lua_pop(L_, 1);
    return out;
  }

  lua_State* L_;
  std::set<const void*> seen_;
};

}  // namespace

nlohmann::json value_identity(lua_State* L, int index) {
  // A hoplab object's identity (a terrain over a Lua function) may call back here with a fresh
  // `seen` set, so a cycle through such an object (a function whose upvalue is the terrain made
  // from it) is bounded by the nesting of these calls, not by `seen`.
  thread_local int nesting = 0;
  if (nesting >= kDepth)
    return unverified("nested deeper than " + std::to_string(kDepth) +
                      " through hoplab objects (a cycle?)");
  struct Nesting {
    Nesting() { ++nesting; }
    ~Nesting() { --nesting; }
  } guard;
  return Identity(L).of(index, 0);
}

}  // namespace hoplab::lua
