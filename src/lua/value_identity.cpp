#include "hoplab/lua/value_identity.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include "hoplab/analysis/study_identity.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/sim/leg_sim.hpp"

namespace hoplab::lua {
namespace {

constexpr int kDepth = 6;

// "0x1.8p+1": the exact bits of a number, also NaN and infinities.
std::string exact_number(lua_State* L, int index) {
  if (lua_isinteger(L, index)) return std::to_string(lua_tointeger(L, index));
  char text[64];
  std::snprintf(text, sizeof text, "%a", lua_tonumber(L, index));
  return text;
}

int collect_bytes(lua_State*, const void* data, size_t size, void* out) {
  static_cast<std::string*>(out)->append(static_cast<const char*>(data), size);
  return 0;
}

class Identity {
 public:
  explicit Identity(lua_State* L) : L_(L) {}

  nlohmann::json of(int index, int depth) {
    index = lua_absindex(L_, index);
    luaL_checkstack(L_, 8, "hoplab value identity");
    switch (lua_type(L_, index)) {
      case LUA_TNUMBER:
        return {{"number", exact_number(L_, index)}};
      case LUA_TSTRING:
        return std::string(lua_tostring(L_, index), lua_rawlen(L_, index));
      case LUA_TBOOLEAN:
        return static_cast<bool>(lua_toboolean(L_, index));
      case LUA_TNIL:
        return nullptr;
      default:
        break;
    }
    const void* address = lua_topointer(L_, index);
    if (depth >= kDepth) return "(nested deeper than " + std::to_string(kDepth) + ")";
    if (!seen_.insert(address).second) return "(seen before)";
    if (lua_istable(L_, index)) return table(index, depth);
    if (lua_isfunction(L_, index)) return function(index, depth);
    if (lua_type(L_, index) == LUA_TUSERDATA) return object(index, depth);
    return describe_value(L_, index);
  }

 private:
  // The entries in the order of their keys' text, so what is followed first (and a value met
  // twice named "seen before") does not depend on Lua's hash order.
  nlohmann::json table(int index, int depth) {
    std::vector<std::pair<std::string, int>> keys;  // the key's text, its slot in `slots`
    lua_newtable(L_);
    const int slots = lua_gettop(L_);
    lua_pushnil(L_);
    while (lua_next(L_, index)) {
      lua_pop(L_, 1);
      const std::string key = lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1)
                              : lua_type(L_, -1) == LUA_TNUMBER
                                  ? "[" + exact_number(L_, -1) + "]"
                                  : "[" + describe_value(L_, -1) + "]";
      keys.emplace_back(key, static_cast<int>(keys.size()) + 1);
      lua_pushvalue(L_, -1);
      lua_rawseti(L_, slots, keys.back().second);
    }
    std::sort(keys.begin(), keys.end());
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [key, slot] : keys) {
      lua_rawgeti(L_, slots, slot);
      lua_rawget(L_, index);
      out.push_back({key, of(-1, depth + 1)});
      lua_pop(L_, 1);
    }
    lua_pop(L_, 1);
    return out;
  }

  nlohmann::json function(int index, int depth) {
    nlohmann::json out = nlohmann::json::object();
    if (lua_iscfunction(L_, index)) {
      const Registered registered = find_registered(L_, index);
      out["c_function"] = registered.name.empty() ? "(a C function)" : registered.name;
    } else {
      std::string code;
      lua_pushvalue(L_, index);
      lua_dump(L_, collect_bytes, &code, 1);  // 1: no debug information (lines, names)
      lua_pop(L_, 1);
      char fingerprint[17];
      std::uint64_t hash = 0xcbf29ce484222325ull;
      for (char c : code) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
      std::snprintf(fingerprint, sizeof fingerprint, "%016llx",
                    static_cast<unsigned long long>(hash));
      out["code"] = fingerprint;
    }
    nlohmann::json upvalues = nlohmann::json::array();
    for (int i = 1;; ++i) {
      const char* name = lua_getupvalue(L_, index, i);
      if (!name) break;
      // _ENV is the globals table: the whole environment, not what the function depends on.
      upvalues.push_back(std::strcmp(name, "_ENV") == 0 ? nlohmann::json("_ENV")
                                                        : of(-1, depth + 1));
      lua_pop(L_, 1);
    }
    out["upvalues"] = upvalues;
    return out;
  }

  nlohmann::json object(int index, int depth) {
    nlohmann::json out = {{"class", describe_value(L_, index)}};
    if (const StepModel* model = test_object<StepModel>(L_, index))
      out["parameters"] = model_identity(*model);
    else if (const LegSim* sim = test_object<LegSim>(L_, index))
      out["parameters"] = to_json(sim->params());
    else if (const LegParams* leg = test_object<LegParams>(L_, index))
      out["parameters"] = to_json(*leg);
    else if (const auto* terrain = test_object<std::shared_ptr<const Terrain>>(L_, index))
      out["terrain"] = terrain_identity(**terrain);
    else if (const Trace* trace = test_object<Trace>(L_, index))
      out["trace"] = trace_identity(*trace);
    if (lua_getiuservalue(L_, index, 1) != LUA_TNONE) out["attached"] = of(-1, depth + 1);
    lua_pop(L_, 1);
    return out;
  }

  static nlohmann::json trace_identity(const Trace& trace) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (std::size_t c = 0; c < trace.column_count(); ++c)
      for (double v : trace.column(c)) {
        unsigned char bytes[sizeof v];
        std::memcpy(bytes, &v, sizeof v);
        for (unsigned char b : bytes) hash = (hash ^ b) * 0x100000001b3ull;
      }
    return {{"columns", trace.names()}, {"rows", trace.row_count()}, {"values", hash}};
  }

  lua_State* L_;
  std::set<const void*> seen_;
};

}  // namespace

nlohmann::json value_identity(lua_State* L, int index) {
  return Identity(L).of(index, 0);
}

}  // namespace hoplab::lua
