#include "interrupt_hook.hpp"

#include <csignal>

#include "hoplab/core/interrupt.hpp"

namespace hoplab::lua {
namespace {

constexpr int kHookInstructions = 1000;  // the hook runs every this many VM instructions
constexpr const char* kInterruptClass = "hoplab.Interrupted";
struct sigaction previous_action;

int interrupt_tostring(lua_State* L) {
  lua_getfield(L, 1, "message");
  return 1;
}

void interrupt_hook(lua_State* L, lua_Debug*) {
  if (!interrupt_requested()) return;
  clear_interrupt();
  push_interrupt_error(L, "interrupted");
  lua_error(L);
}

extern "C" void on_sigint(int) {
  request_interrupt();
}

}  // namespace

void install_interrupt_hook(lua_State* L) {
  lua_sethook(L, interrupt_hook, LUA_MASKCOUNT, kHookInstructions);
}

void push_interrupt_error(lua_State* L, const std::string& message) {
  lua_createtable(L, 0, 1);
  lua_pushstring(L, message.c_str());
  lua_setfield(L, -2, "message");
  if (luaL_newmetatable(L, kInterruptClass)) {
    lua_pushcfunction(L, interrupt_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pushboolean(L, 0);
    lua_setfield(L, -2, "__metatable");
  }
  lua_setmetatable(L, -2);
}

bool is_interrupt_error(lua_State* L, int index) {
  if (lua_type(L, index) != LUA_TTABLE || !lua_getmetatable(L, index)) return false;
  luaL_getmetatable(L, kInterruptClass);
  const bool same = lua_rawequal(L, -1, -2);
  lua_pop(L, 2);
  return same;
}

InterruptScope::InterruptScope() {
  // An ignored SIGINT (nohup, `trap '' INT`) stays ignored (issue 27: it was overridden).
  sigaction(SIGINT, nullptr, &previous_action);
  if (previous_action.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &previous_action);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previous_action, nullptr);
}

}  // namespace hoplab::lua
