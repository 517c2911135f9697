// The API contract, checked for every function and method hoplab registers: each has a spec,
// help() shows every option it reads and every field it returns, its example runs, and what it
// returns has the fields its spec documents.
#include <filesystem>
#include <set>
#include <sstream>

#include "help_text.hpp"
#include "hoplab/lua/binding.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

// One object of every class, to reach its methods.
const std::map<std::string, std::string>& samples() {
  static const std::map<std::string, std::string> chunks = {
      {"hop.Trace", "return hop.trace{columns = {'t'}}"},
      {"hop.Leg", "return hop.leg{}"},
      {"hop.Slip", "return hop.slip{}"},
      {"hop.Slipic", "return hop.slipic{}"},
      {"hop.LegSim", "return hop.legsim{}"},
      {"hop.LegSimModel", "return hop.legsim{}:model()"},
      {"hop.Terrain", "return hop.terrain.flat(0)"},
      {"hop.Deadbeat", "return hop.deadbeat{model = hop.slip{}}"},
  };
  return chunks;
}

// A call of each function whose spec documents returned fields, returning that result.
const std::map<std::string, std::string>& result_calls() {
  static const std::map<std::string, std::string> calls = {
      {"m:step", "return hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.42}"},
      {"m:trajectory", "return hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 2}"},
      {"m:apex_map", "return hop.slip{}:apex_map{y = 0.5, alpha = 0.42, E = 43.4}"},
      {"m:fixed_points", "return hop.slip{}:fixed_points{alpha = hop.deg(26), E = 43.4}[1]"},
      {"m:periodic_alpha", "return hop.slip{}:periodic_alpha{y = 0.5, vx = 2.5}"},
      {"m:periodic_k", "return hop.slip{}:periodic_k{y = 0.5, vx = 2.5, alpha = 0.42}"},
      {"m:basin", "return hop.slip{}:basin{alpha = hop.deg(26), E = 43.4}[1]"},
      {"deadbeat:plan",
       "return hop.deadbeat{model = hop.slip{}}:plan{apex = {y = 0.5, vx = 2.5}, target = "
       "{y = 0.5}}"},
      {"deadbeat:crossing",
       "return hop.deadbeat{model = hop.slipic{}}:crossing{apex = {y = 0.5, vx = 2.5}, hops = 2}"},
      {"legsim:run", "return hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.32, steps = 1}"},
      {"hop.knee_torque",
       "return hop.knee_torque{trace = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.32}.trace}"},
      {"hop.fit_leg",
       "return hop.fit_leg{targets = {'fig2_alpha'}, free = {'shank.mass'}, max_evaluations = 3, "
       "quiet = true}"},
      {"hop.leg_readouts", "return hop.leg_readouts{targets = {'fig2_alpha'}}"},
      {"hop.leg_targets", "return hop.leg_targets()[1]"},
      {"hop.sweep",
       "return select(2, hop.sweep{model = hop.slip{}, alpha = 0.4, E = 35, y = hop.range(0.3, "
       "0.6, 5), terrain = function() error('boom') end, on_error = 'record'})[1]"},
      {"m:stability_map",
       "return select(2, hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.4, n_alpha = 2, "
       "k_min = 3000, k_max = 4000, n_k = 2, E = 35, y_min = 0.3, y_max = 0.6, n = 5, "
       "terrain = function() error('boom') end, on_error = 'record'})[1]"},
      {"hop.periodic_scan",
       "return select(2, hop.periodic_scan{model = hop.slip{}, y = {0.1, 0.5}, vx = 2, "
       "on_error = 'record'})[1]"},
      {"hop.map",
       "return select(2, hop.map{n = 2, fn = function(i) if i == 2 then error('boom') end "
       "return {x = i} end, on_error = 'record'})[1]"},
      {"hop.viability",
       "return hop.viability{model = hop.slip{}, state = {s = hop.range(0.6, 0.9, 4)}, E = 35, "
       "action = {alpha = hop.range(0.3, 0.5, 3)}, target = {s = 0.8}, terrain_disturbance = "
       "{-0.01, 0, 0.01}}"},
      {"leg:params", "return hop.leg{}:params()"},
      {"leg:cog", "return hop.leg{}:cog{0, 0.3, 0.9, -1.1}"},
      {"leg:posture", "return hop.leg{}:posture{alpha = 0.3, l = 0.3}"},
      {"leg:impact_loss", "return hop.leg{}:impact_loss{alpha = 0.3, l = 0.3, vx = 2.5, vy = -2}"},
      {"leg:osc_torque",
       "return hop.leg{}:osc_torque{q = {0, 0.3, 0.9, -1.1}, qd = {0, 0, 0, 0}, F = {0, 50}}"},
  };
  return calls;
}

class ApiContractTest : public LuaTest {
 protected:
  // Every registered function and method: its registered name and spec.
  std::vector<Registered> everything() {
    std::vector<Registered> found;
    lua_getglobal(L(), "hop");
    collect(lua_gettop(L()), found);
    lua_getfield(L(), -1, "terrain");
    collect(lua_gettop(L()), found);
    lua_settop(L(), 0);
    for (const auto& [name, chunk] : samples()) {
      EXPECT_EQ(luaL_dostring(L(), chunk.c_str()), LUA_OK) << name;
      for (const Registered& method : class_methods(L(), -1)) found.push_back(method);
      lua_settop(L(), 0);
    }
    return found;
  }

  void collect(int table, std::vector<Registered>& found) {
    lua_pushnil(L());
    while (lua_next(L(), table)) {
      if (lua_isfunction(L(), -1)) found.push_back(find_registered(L(), -1));
      lua_pop(L(), 1);
    }
  }

  // The class names registered (metatables that hoplab made).
  std::set<std::string> classes() {
    std::set<std::string> names;
    lua_pushnil(L());
    while (lua_next(L(), LUA_REGISTRYINDEX)) {
      if (lua_type(L(), -2) == LUA_TSTRING && lua_istable(L(), -1)) {
        lua_getfield(L(), -1, "__hoplab_class");
        if (lua_islightuserdata(L(), -1)) names.insert(lua_tostring(L(), -3));
        lua_pop(L(), 1);
      }
      lua_pop(L(), 1);
    }
    return names;
  }
};

// "x, y" -> {"x", "y"}
std::vector<std::string> names_of(const std::string& field) {
  std::vector<std::string> names;
  std::stringstream list(field);
  for (std::string name; std::getline(list, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    names.push_back(name);
  }
  return names;
}

TEST_F(ApiContractTest, EveryClassHasASampleHere) {
  for (const std::string& name : classes())
    EXPECT_TRUE(samples().count(name)) << name << " has no sample object in this test";
}

TEST_F(ApiContractTest, EveryFunctionHasASpecAndHelpShowsAllOfIt) {
  const auto functions = everything();
  EXPECT_GE(functions.size(), 40u);
  for (const Registered& f : functions) {
    ASSERT_NE(f.spec, nullptr) << f.name << " has no spec";
    EXPECT_FALSE(f.spec->summary.empty()) << f.name;
    const std::string help = function_help(*f.spec, f.name, 100);
    EXPECT_EQ(help.rfind(f.name, 0), 0u) << help;
    for (const Param& param : f.spec->params) {
      EXPECT_NE(help.find("  " + param.name + " "), std::string::npos)
          << f.name << ": " << param.name;
      EXPECT_FALSE(param.doc.empty() && param.type != ParamType::value)
          << f.name << ": " << param.name;
    }
    if (!f.spec->fields) continue;
    for (const Field& field : *f.spec->fields)
      EXPECT_NE(help.find(field.name), std::string::npos) << f.name << ": " << field.name;
  }
}

TEST_F(ApiContractTest, EveryExampleRuns) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hoplab-examples";
  std::filesystem::create_directories(dir);
  for (const Registered& f : everything()) {
    if (!f.spec || f.spec->example.empty()) continue;
    Runtime fresh({dir, "test", {}});
    lua_State* L = fresh.state();
    ASSERT_EQ(luaL_loadbufferx(L, f.spec->example.data(), f.spec->example.size(), "=example", "t"),
              LUA_OK)
        << f.name;
    EXPECT_EQ(fresh.report(fresh.call(0, 0), "example: "), RunStatus::ok) << f.name;
  }
  std::filesystem::remove_all(dir);
}

TEST_F(ApiContractTest, ResultsHaveTheFieldsTheirSpecsDocument) {
  for (const Registered& f : everything()) {
    if (!f.spec || !f.spec->fields) continue;
    auto call = result_calls().find(f.spec->name);
    ASSERT_NE(call, result_calls().end())
        << f.spec->name << " documents fields but has no call here";
    ASSERT_EQ(luaL_dostring(L(), call->second.c_str()), LUA_OK) << lua_tostring(L(), -1);
    ASSERT_TRUE(lua_istable(L(), -1)) << f.spec->name;
    for (const Field& field : *f.spec->fields) {
      const bool conditional = field.doc.rfind("when not ok", 0) == 0 ||
                               field.doc.rfind("with ", 0) == 0 ||
                               field.name.find('[') != std::string::npos;
      if (conditional) continue;
      for (const std::string& name : names_of(field.name)) {
        lua_getfield(L(), -1, name.c_str());
        EXPECT_FALSE(lua_isnil(L(), -1)) << f.spec->name << " returns no " << name;
        lua_pop(L(), 1);
      }
    }
    lua_settop(L(), 0);
  }
}

}  // namespace
}  // namespace hoplab::lua
