#pragma once
// A trace that a running hoplab function reads while it calls back into Lua (hop.plot's where=,
// hop.view's run=, the terrain function of a run hop.animate draws) is locked for that call:
// C++ holds its row count, row indices and column references meanwhile, and a callback that
// pushed to it would invalidate them. Every method that changes a trace calls check_unlocked
// first, so such a push is an error that names the call reading the trace.
#include <lua.hpp>

#include "hoplab/core/trace.hpp"

namespace hoplab::lua {

class TraceLock {
 public:
  // Locks `trace` for the hoplab function running on L (the name it was registered under,
  // "hop.plot") until the lock is destroyed. The trace must stay referenced meanwhile (Options
  // anchors every object it reads).
  TraceLock(lua_State* L, const Trace& trace);
  ~TraceLock();
  TraceLock(TraceLock&& other) noexcept;
  TraceLock(const TraceLock&) = delete;
  TraceLock& operator=(const TraceLock&) = delete;
  TraceLock& operator=(TraceLock&&) = delete;

 private:
  const Trace* trace_;
};

// Throws InputError "the trace (t, y) is being read by hop.plot, ..." when a lock holds `trace`.
void check_unlocked(const Trace& trace);

}  // namespace hoplab::lua
