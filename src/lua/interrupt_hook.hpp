#pragma once
// Ctrl-C while Lua runs. The SIGINT handler only flags the interrupt (core/interrupt.hpp), which
// C++ loops poll; a count hook installed on the main state, and inherited by every coroutine
// made from it, raises the interrupt error within a few thousand Lua instructions, wherever the
// Lua code runs. Raising it clears the flag, so a pcall that catches it leaves no interrupt
// behind. The interrupt error is an object (it prints as "interrupted ...") that the runtime
// tells apart from every other error: only an uncaught interrupt ends a run with status 130.
#include <lua.hpp>
#include <string>

#include "hoplab/lua/interrupt.hpp"  // is_interrupt_error

namespace hoplab::lua {

// Installs the count hook on L; every coroutine created from L afterwards inherits it.
void install_interrupt_hook(lua_State* L);

// Pushes an interrupt error object with `message` ("interrupted after 3 of 10 cells").
void push_interrupt_error(lua_State* L, const std::string& message);

// Installs the SIGINT handler for the lifetime of the object.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

}  // namespace hoplab::lua
