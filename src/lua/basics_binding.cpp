// hop.deg, hop.todeg, hop.version and help().
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hoplab/core/version.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"

namespace hoplab::lua {
namespace {

int deg(lua_State* L) {
  lua_pushnumber(L, check_number(L, 1, "degrees") * M_PI / 180.0);
  return 1;
}

int todeg(lua_State* L) {
  lua_pushnumber(L, check_number(L, 1, "radians") * 180.0 / M_PI);
  return 1;
}

void print_doc(const FunctionDoc& doc) {
  std::printf("  %s\n      %s\n", doc.signature.c_str(), doc.summary.c_str());
}

// Documented functions among the fields of the table at `index`, sorted by name.
void print_table_docs(lua_State* L, int index) {
  index = lua_absindex(L, index);
  std::vector<FunctionDoc> docs;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    FunctionDoc doc = find_function_doc(L, -1);
    if (!doc.signature.empty()) docs.push_back(doc);
    lua_pop(L, 1);
  }
  std::sort(docs.begin(), docs.end(),
            [](const FunctionDoc& a, const FunctionDoc& b) { return a.signature < b.signature; });
  for (const auto& doc : docs) print_doc(doc);
}

// Resolves "hop.slip" or "Trace" style names to a value on the stack.
void push_by_name(lua_State* L, const std::string& name) {
  lua_pushglobaltable(L);
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t dot = name.find_first_of(".:", start);
    std::string part =
        name.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!lua_istable(L, -1) && !lua_isuserdata(L, -1)) {
      lua_pop(L, 1);
      lua_pushnil(L);
      return;
    }
    lua_getfield(L, -1, part.c_str());
    lua_remove(L, -2);
    if (dot == std::string::npos) return;
    start = dot + 1;
  }
}

int help(lua_State* L) {
  if (lua_isnoneornil(L, 1)) {
    std::printf(
        "hoplab %s: spring-mass running experiments in Lua.\n"
        "help(x) describes a function or object, e.g. help(hop.trace) or help(tr).\n"
        "Keys: Tab completes names and methods, Up/Down walk the history, Ctrl-C stops a run,\n"
        "Ctrl-D leaves. Angles are radians (hop.deg(17.8)), units SI.\n\nhop:\n",
        kVersion);
    lua_getglobal(L, "hop");
    print_table_docs(L, -1);
    std::fflush(stdout);
    return 0;
  }
  if (lua_type(L, 1) == LUA_TSTRING) {
    push_by_name(L, lua_tostring(L, 1));
    lua_replace(L, 1);
  }
  if (lua_isuserdata(L, 1) && lua_getmetatable(L, 1)) {
    lua_pop(L, 1);
    FunctionDoc doc = class_doc(L, 1);
    std::printf("%s: %s\nmethods:\n", doc.signature.c_str(), doc.summary.c_str());
    for (const auto& [name, method] : class_methods(L, 1)) print_doc(method);
  } else if (lua_istable(L, 1)) {
    print_table_docs(L, 1);
  } else {
    FunctionDoc doc = find_function_doc(L, 1);
    if (doc.signature.empty())
      std::printf("no help for %s\n", describe_value(L, 1).c_str());
    else
      std::printf("%s\n  %s\n", doc.signature.c_str(), doc.summary.c_str());
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace

void open_hop_basics(lua_State* L, int hop) {
  set_function(L, hop, "deg", protected_function<deg>,
               {"hop.deg(degrees) -> radians", "degrees to radians (the API takes radians)"});
  set_function(L, hop, "todeg", protected_function<todeg>,
               {"hop.todeg(radians) -> degrees", "radians to degrees"});
  lua_pushstring(L, kVersion);
  lua_setfield(L, hop, "version");
  set_function(L, hop, "help", protected_function<help>,
               {"help(), help(x), help(\"hop.name\")",
                "list hop's functions, or describe a function or an object and its methods"});
  lua_getfield(L, hop, "help");
  lua_setglobal(L, "help");
}

}  // namespace hoplab::lua
