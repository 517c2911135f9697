#include "hoplab/lua/interrupt_hook.hpp"

#include <csignal>

#include "hoplab/core/interrupt.hpp"

namespace hoplab::lua {
namespace {

lua_State* volatile interrupted_state = nullptr;
struct sigaction previous_action;

void stop_hook(lua_State* L, lua_Debug*) {
  lua_sethook(L, nullptr, 0, 0);
  luaL_error(L, "interrupted");
}

extern "C" void on_sigint(int) {
  request_interrupt();
  if (lua_State* L = interrupted_state)
    lua_sethook(L, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

}  // namespace

InterruptScope::InterruptScope(lua_State* L) {
  interrupted_state = L;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &previous_action);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previous_action, nullptr);
  lua_sethook(interrupted_state, nullptr, 0, 0);
  interrupted_state = nullptr;
}

}  // namespace hoplab::lua
