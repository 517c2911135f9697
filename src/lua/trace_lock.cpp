#include "trace_lock.hpp"

#include <iterator>
#include <map>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/binding.hpp"

namespace hoplab::lua {
namespace {

// The functions reading each locked trace, in the order they locked it (a multimap keeps equal
// keys in insertion order). Lua runs on one thread per state, and a locked trace stays
// referenced, so its address names it while it is locked.
thread_local std::multimap<const Trace*, std::string> readers;

std::string describe_columns(const Trace& trace) {
  std::string text;
  for (const std::string& name : trace.names()) text += (text.empty() ? "" : ", ") + name;
  if (text.size() > kMaxShownValue) text = text.substr(0, kMaxShownValue - 3) + "...";
  return text;
}

}  // namespace

TraceLock::TraceLock(lua_State* L, const Trace& trace) : trace_(&trace) {
  readers.emplace(trace_, current_function_name(L));
}

TraceLock::~TraceLock() {
  if (trace_) readers.erase(std::prev(readers.upper_bound(trace_)));
}

TraceLock::TraceLock(TraceLock&& other) noexcept : trace_(other.trace_) {
  other.trace_ = nullptr;
}

void check_unlocked(const Trace& trace) {
  auto [first, last] = readers.equal_range(&trace);
  if (first == last) return;
  const std::string& reader = std::prev(last)->second;  // the innermost call
  throw InputError("the trace (" + describe_columns(trace) + ") is being read by " + reader +
                   ", which called back into Lua: a trace cannot change while a call reads it "
                   "(change it after " +
                   reader + " returns)");
}

}  // namespace hoplab::lua
