#pragma once
// Ctrl-C while Lua runs: the SIGINT handler flags the interrupt (polled by C++ loops) and sets a
// Lua hook that raises "interrupted" at the next Lua instruction, as lua.c does.
#include <lua.hpp>

namespace hoplab::lua {

// Installs the SIGINT handler for the lifetime of the object, aimed at L.
class InterruptScope {
 public:
  explicit InterruptScope(lua_State* L);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

}  // namespace hoplab::lua
