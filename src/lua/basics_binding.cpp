// hop.deg, hop.todeg, hop.version and help().
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "help_text.hpp"
#include "hoplab/core/suggestion.hpp"
#include "hoplab/core/version.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "run_result.hpp"

namespace hoplab::lua {
namespace {

// help() lists hop from this reference, so `hop = nil` cannot break it.
constexpr const char* kHopKey = "hoplab.hop";

// Fields of hop that are values, not functions: what help() says of them.
const std::vector<std::pair<std::string, std::string>>& value_docs() {
  static const std::vector<std::pair<std::string, std::string>> docs = {
      {"version", "the hoplab version string"},
      {"terrain", "terrain profiles: flat, steps, from_csv, random_steps"},
      {"interrupted_study",
       "the finished cells of a study (hop.sweep, m:stability_map, hop.map) that Ctrl-C or a "
       "failing cell stopped (a hop.Trace)"},
      {"mpi",
       "{rank =, size =, built =}: this process's MPI rank and the number of ranks (0 and 1 "
       "unless started by mpirun or srun), and whether hoplab was built with MPI"},
  };
  return docs;
}

const FunctionSpec& deg_spec() {
  static const FunctionSpec spec{"hop.deg",
                                 "degrees to radians (the API takes radians)",
                                 {number("degrees", "deg", Param::kRequired, "an angle")},
                                 CallShape::positional,
                                 "radians",
                                 nullptr,
                                 nullptr,
                                 "alpha = hop.deg(17.8)"};
  return spec;
}

int deg(lua_State* L) {
  lua_pushnumber(L, Arguments(L, deg_spec()).number(1) * M_PI / 180.0);
  return 1;
}

const FunctionSpec& todeg_spec() {
  static const FunctionSpec spec{
      "hop.todeg",
      "radians to degrees (NaN stays NaN, as in a sweep row without a fixed point)",
      {number("radians", "rad", Param::kRequired, "an angle", Rule::any_number())},
      CallShape::positional,
      "degrees",
      nullptr,
      nullptr,
      "print(hop.todeg(math.pi / 2))"};
  return spec;
}

int todeg(lua_State* L) {
  lua_pushnumber(L, Arguments(L, todeg_spec()).number(1) * 180.0 / M_PI);
  return 1;
}

const FunctionSpec& help_spec() {
  static const FunctionSpec spec{
      "help",
      "help() lists everything in hop; help(x) describes a function (options with units and "
      "defaults, what it returns, its trace columns, an example) or an object and its methods; "
      "help(\"hop.slip\") and help(\"s:step\") look a name up",
      {value("x", "function | object | name", "none", "what to describe")},
      CallShape::positional};
  return spec;
}

// Resolves "hop.slip", "s:step" or "hop.terrain.steps" to a value on the stack (raw lookups;
// nothing of the user's runs); false when a part is missing.
bool push_by_name(lua_State* L, const std::string& name) {
  lua_pushglobaltable(L);
  std::size_t start = 0;
  while (true) {
    const std::size_t end = name.find_first_of(".:", start);
    const std::string part = name.substr(start, end == std::string::npos ? end : end - start);
    if (lua_istable(L, -1)) {
      lua_pushstring(L, part.c_str());
      lua_rawget(L, -2);
    } else if (lua_isuserdata(L, -1) && luaL_getmetafield(L, -1, "__index") == LUA_TTABLE) {
      lua_pushstring(L, part.c_str());
      lua_rawget(L, -2);
      lua_remove(L, -2);
    } else {
      lua_pop(L, 1);
      return false;
    }
    lua_remove(L, -2);
    if (lua_isnil(L, -1)) {
      lua_pop(L, 1);
      return false;
    }
    if (end == std::string::npos) return true;
    start = end + 1;
  }
}

// The entries of a table of hop functions and values, sorted: "  hop.slip   summary".
void print_table(lua_State* L, int index, const std::string& prefix, int width) {
  index = lua_absindex(L, index);
  std::vector<std::pair<std::string, std::string>> entries;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    if (lua_type(L, -2) == LUA_TSTRING) {
      const std::string key = lua_tostring(L, -2);
      Registered found = find_registered(L, -1);
      std::string summary = found.spec ? found.spec->summary : "";
      for (const auto& [name, doc] : value_docs())
        if (!found.spec && name == key) summary = doc;
      if (const ClassSpec* object = summary.empty() ? find_class(L, -1) : nullptr)
        summary = object->name + ": " + object->summary;
      if (summary.empty()) summary = std::string("a ") + luaL_typename(L, -1);
      entries.emplace_back(found.spec ? found.name : prefix + key, summary);
    }
    lua_pop(L, 1);
  }
  std::sort(entries.begin(), entries.end());
  for (const auto& [name, summary] : entries)
    std::printf("%s\n", overview_line(name, summary, width).c_str());
}

void print_overview(lua_State* L, int width) {
  std::printf(
      "hoplab %s: spring-mass running experiments in Lua.\n"
      "help(x) describes a function or object, e.g. help(hop.slip), help(hop.slip{}) or "
      "help(\"s:step\").\nKeys: Tab completes names and methods, Up/Down walk the history, "
      "Ctrl-C stops a run, Ctrl-D leaves.\nAngles are radians (hop.deg(17.8)), units SI.\n\n",
      kVersion);
  lua_getfield(L, LUA_REGISTRYINDEX, kHopKey);
  print_table(L, -1, "hop.", width);
  lua_pushstring(L, "terrain");
  if (lua_rawget(L, -2) == LUA_TTABLE) {
    std::printf("\n");
    print_table(L, -1, "hop.terrain.", width);
  }
  lua_pop(L, 2);
}

void print_object(lua_State* L, int index, const ClassSpec& spec, int width) {
  std::printf("%s: %s\n\nMethods (help(obj.method) for the options of each):\n", spec.name.c_str(),
              wrap(spec.summary, width, 2, static_cast<int>(spec.name.size()) + 2).c_str());
  for (const Registered& method : class_methods(L, index))
    if (method.spec)
      std::printf("%s\n", overview_line(method.name, method.spec->summary, width).c_str());
}

// help(run) and help("hop.Run"): a run result's or step result's fields.
void print_result(const std::string& name, const std::vector<Field>& fields, int width) {
  const std::string what = name == "hop.Run"
                               ? "the result of a run (m:trajectory, sim:run); hops[i] are "
                                 "step results (help(\"hop.Step\"))"
                               : "the result of one step (m:step), and each hop of a run";
  std::printf("%s", fields_help(name + ": " + what + ". Fields:", fields, width).c_str());
}

// help("sim:run") with no variable sim: the method run of every class that has one (the help of
// the one, or the list of several). False when no class has it.
bool help_by_method_name(const std::string& name, const std::vector<Registered>& functions,
                         int width) {
  const std::size_t colon = name.find(':');
  if (colon == std::string::npos) return false;
  std::vector<Registered> same;
  for (const Registered& found : functions) {
    const std::size_t its_colon = found.name.find(':');
    if (found.spec && its_colon != std::string::npos &&
        found.name.substr(its_colon) == name.substr(colon))
      same.push_back(found);
  }
  std::sort(same.begin(), same.end(),
            [](const Registered& a, const Registered& b) { return a.name < b.name; });
  if (same.size() == 1)
    std::printf("%s", function_help(*same[0].spec, same[0].name, width).c_str());
  if (same.size() > 1) {
    std::printf("%s: the method %s of:\n", name.c_str(), name.substr(colon + 1).c_str());
    for (const Registered& found : same)
      std::printf("%s\n", overview_line(found.name, found.spec->summary, width).c_str());
  }
  return !same.empty();
}

// help("slip:step"), help("hop.Slip"), help("hop.Run"): names that are not variables. Prints the
// closest name when nothing has that name.
void help_by_registered_name(lua_State* L, const std::string& name, int width) {
  const std::vector<Registered> functions = registered_functions(L);
  std::vector<std::string> names = {"hop.Run", "hop.Step"};
  for (const Registered& found : functions) {
    if (found.name == name && found.spec) {
      std::printf("%s", function_help(*found.spec, found.name, width).c_str());
      return;
    }
    names.push_back(found.name);
  }
  if (help_by_method_name(name, functions, width)) return;
  if (push_class_metatable(L, name)) {
    print_object(L, lua_gettop(L), *metatable_class(L, lua_gettop(L)), width);
    lua_pop(L, 1);
  } else if (const std::vector<Field>* fields = result_fields(name)) {
    print_result(name, *fields, width);
  } else {
    std::printf("help: no such name: %s%s (help() lists everything)\n", name.c_str(),
                did_you_mean(name, names).c_str());
  }
}

int help(lua_State* L) {
  const int width = terminal_width();
  if (lua_gettop(L) == 0) {
    print_overview(L, width);
  } else if (lua_isnil(L, 1)) {
    std::printf("help: nil has nothing to describe (a misspelt name?); help() lists everything\n");
  } else if (lua_type(L, 1) == LUA_TSTRING) {
    const std::string name = lua_tostring(L, 1);
    if (!push_by_name(L, name)) {
      help_by_registered_name(L, name, width);
      std::fflush(stdout);
      return 0;
    }
    const int type = lua_type(L, -1);
    if (type != LUA_TFUNCTION && type != LUA_TTABLE && type != LUA_TUSERDATA) {
      // A value such as hop.version: the name would otherwise be looked up again as its value.
      std::printf("%s = %s\n", name.c_str(), describe_value(L, -1).c_str());
      std::fflush(stdout);
      return 0;
    }
    lua_replace(L, 1);
    return help(L);
  } else if (Registered found = find_registered(L, 1); found.spec) {
    std::printf("%s", function_help(*found.spec, found.name, width).c_str());
  } else if (const ClassSpec* spec = find_class(L, 1)) {
    print_object(L, 1, *spec, width);
  } else if (const std::vector<Field>* fields = result_fields(L, 1)) {
    luaL_getmetafield(L, 1, "__name");
    print_result(lua_tostring(L, -1), *fields, width);
  } else if (lua_istable(L, 1)) {
    print_table(L, 1, "", width);
  } else {
    std::printf("help: no help for %s (not a hoplab function or object)\n",
                describe_value(L, 1).c_str());
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace

void push_hop_table(lua_State* L) {
  lua_getfield(L, LUA_REGISTRYINDEX, kHopKey);
}

void open_hop_basics(lua_State* L, int hop) {
  set_function(L, hop, "deg", protected_function<deg>, deg_spec());
  set_function(L, hop, "todeg", protected_function<todeg>, todeg_spec());
  lua_pushstring(L, kVersion);
  lua_setfield(L, hop, "version");
  set_function(L, hop, "help", protected_function<help>, help_spec());
  lua_getfield(L, hop, "help");
  lua_setglobal(L, "help");
  lua_pushvalue(L, hop);
  lua_setfield(L, LUA_REGISTRYINDEX, kHopKey);
}

}  // namespace hoplab::lua
