#include "hoplab/lua/runtime.hpp"

#include <cstdio>
#include <stdexcept>

#include "bindings.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/lua/safe_loading.hpp"
#include "interrupt_hook.hpp"

namespace hoplab::lua {
namespace {

// lua.c's message handler: the message plus a traceback. An interrupt error stays as it is, so
// the runtime can tell it from other errors.
int traceback_handler(lua_State* L) {
  if (is_interrupt_error(L, 1)) {
    lua_getfield(L, 1, "message");
    luaL_traceback(L, L, lua_tostring(L, -1), 1);
    push_interrupt_error(L, lua_tostring(L, -1));
    return 1;
  }
  const char* message = lua_tostring(L, 1);
  if (!message) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    message = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, message, 1);
  return 1;
}

int to_text(lua_State* L) {
  luaL_tolstring(L, 1, nullptr);
  return 1;
}

// The text of the value on top of the stack, made in protected mode (a __tostring may raise).
std::string error_text(lua_State* L) {
  if (lua_type(L, -1) == LUA_TSTRING) return lua_tostring(L, -1);
  lua_pushcfunction(L, to_text);
  lua_pushvalue(L, -2);
  if (lua_pcall(L, 1, 1, 0) != LUA_OK || lua_type(L, -1) != LUA_TSTRING) {
    lua_pop(L, 1);
    return std::string("(error object is a ") + luaL_typename(L, -1) + " value)";
  }
  std::string text = lua_tostring(L, -1);
  lua_pop(L, 1);
  return text;
}

void open_hop(lua_State* L) {
  lua_newtable(L);
  int hop = lua_gettop(L);
  open_hop_basics(L, hop);
  open_trace(L, hop);
  open_leg(L, hop);
  open_slip(L, hop);
  open_slipic(L, hop);
  open_range(L, hop);
  open_sweep(L, hop);
  open_map(L, hop);
  open_periodic_scan(L, hop);
  open_viability(L, hop);
  open_plot(L, hop);
  open_terrain(L, hop);
  open_deadbeat(L, hop);
  open_legsim(L, hop);
  open_animate(L, hop);
  open_fit(L, hop);
  open_speeds(L, hop);
  lua_setglobal(L, "hop");
  lua_newtable(L);
  lua_setglobal(L, "params");
}

}  // namespace

Runtime::Runtime(RunContext context) : L_(luaL_newstate()), context_(std::move(context)) {
  if (!L_) throw std::runtime_error("hoplab: cannot create the Lua state (out of memory)");
  luaL_openlibs(L_);
  restrict_chunk_loading(L_);
  set_run_context(L_, &context_);
  open_hop(L_);
  install_interrupt_hook(L_);
}

Runtime::~Runtime() {
  lua_close(L_);
}

namespace {
// Pushes one --set item: a Lua number when it reads as one, else the string; returns it as JSON.
nlohmann::json push_param_item(lua_State* L, const std::string& item) {
  if (lua_stringtonumber(L, item.c_str()) != 0) return lua_tonumber(L, -1);
  lua_pushstring(L, item.c_str());
  return item;
}
}  // namespace

// "k=4500" -> params.k = 4500; "alphas=16,18,20" (a comma) -> params.alphas = {16, 18, 20}.
void Runtime::set_params(const std::map<std::string, std::string>& params) {
  lua_getglobal(L_, "params");
  for (const auto& [name, value] : params) {
    if (value.find(',') == std::string::npos) {
      context_.params[name] = push_param_item(L_, value);
    } else {
      nlohmann::json list = nlohmann::json::array();
      lua_newtable(L_);
      std::size_t start = 0;
      for (lua_Integer i = 1;; ++i) {
        const std::size_t comma = value.find(',', start);
        list.push_back(push_param_item(L_, value.substr(start, comma - start)));
        lua_rawseti(L_, -2, i);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      context_.params[name] = list;
    }
    lua_setfield(L_, -2, name.c_str());
  }
  lua_pop(L_, 1);
}

void Runtime::set_args(const std::string& program, const std::string& script,
                       const std::vector<std::string>& args) {
  lua_createtable(L_, static_cast<int>(args.size()), 2);
  lua_pushstring(L_, program.c_str());
  lua_rawseti(L_, -2, -1);
  lua_pushstring(L_, script.c_str());
  lua_rawseti(L_, -2, 0);
  for (std::size_t i = 0; i < args.size(); ++i) {
    lua_pushstring(L_, args[i].c_str());
    lua_rawseti(L_, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_setglobal(L_, "arg");
}

int Runtime::call(int nargs, int nresults) {
  int base = lua_gettop(L_) - nargs;
  lua_pushcfunction(L_, traceback_handler);
  lua_insert(L_, base);
  int status;
  {
    InterruptScope interrupt;
    status = lua_pcall(L_, nargs, nresults, base);
  }
  lua_remove(L_, base);
  return status;
}

RunStatus Runtime::report(int lua_status, const char* prefix) {
  if (lua_status == LUA_OK) return RunStatus::ok;
  const bool interrupted = is_interrupt_error(L_, -1);
  const std::string message = error_text(L_);  // an interrupt error prints its message
  std::fflush(stdout);
  std::fprintf(stderr, "%s%s\n", prefix, message.c_str());
  std::fflush(stderr);
  lua_pop(L_, 1);
  return interrupted ? RunStatus::interrupted : RunStatus::error;
}

RunStatus Runtime::run_file(const std::string& path, const std::vector<std::string>& args) {
  int status = luaL_loadfilex(L_, path == "-" ? nullptr : path.c_str(), "t");
  locate_load_error(L_, status, path == "-" ? "=stdin" : ("@" + path).c_str());
  if (status == LUA_ERRFILE) {
    report(status, "hoplab: ");
    return RunStatus::cannot_open;
  }
  if (status == LUA_OK) {
    for (const auto& value : args) lua_pushstring(L_, value.c_str());
    status = call(static_cast<int>(args.size()), 0);
  }
  return report(status, "hoplab: ");
}

RunStatus Runtime::run_chunk(const std::string& chunk, const std::string& chunk_name) {
  int status = luaL_loadbufferx(L_, chunk.data(), chunk.size(), chunk_name.c_str(), "t");
  locate_load_error(L_, status, chunk_name.c_str());
  if (status == LUA_OK) status = call(0, 0);
  return report(status, "hoplab: ");
}

}  // namespace hoplab::lua
