#pragma once
// Ctrl-C for hosts of the Lua runtime other than Runtime::call (the Python module): the SIGINT
// scope that flags an interrupt (core/interrupt.hpp) and the test for the interrupt error the
// hook and hoplab functions raise (src/lua/interrupt_hook.hpp has the rest).
#include <lua.hpp>

namespace hoplab::lua {

// True when the value at `index` is an interrupt error.
bool is_interrupt_error(lua_State* L, int index);

// Installs the SIGINT handler for the lifetime of the object. The handler is process-wide and
// the previous one is kept in one place: only one thread may hold a scope at a time.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

}  // namespace hoplab::lua
