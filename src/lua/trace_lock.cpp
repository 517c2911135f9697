#include "hoplab/lua/trace_lock.hpp"

#include <map>
#include <string>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/binding.hpp"

namespace hoplab::lua {
namespace {

// The functions reading each locked trace, innermost last. Lua runs on one thread per state,
// and a locked trace stays referenced, so its address names it while it is locked.
thread_local std::map<const Trace*, std::vector<std::string>> readers;

std::string describe_columns(const Trace& trace) {
  std::string text;
  for (const std::string& name : trace.names()) text += (text.empty() ? "" : ", ") + name;
  if (text.size() > kMaxShownValue) text = text.substr(0, kMaxShownValue - 3) + "...";
  return text;
}

}  // namespace

TraceLock::TraceLock(lua_State* L, const Trace& trace) : trace_(&trace) {
  readers[trace_].push_back(current_function_name(L));
}

TraceLock::~TraceLock() {
  if (!trace_) return;
  auto it = readers.find(trace_);
  it->second.pop_back();
  if (it->second.empty()) readers.erase(it);
}

TraceLock::TraceLock(TraceLock&& other) noexcept : trace_(other.trace_) {
  other.trace_ = nullptr;
}

void check_unlocked(const Trace& trace) {
  auto it = readers.find(&trace);
  if (it == readers.end()) return;
  const std::string& reader = it->second.back();
  throw InputError("the trace (" + describe_columns(trace) + ") is being read by " + reader +
                   ", which called back into Lua: a trace cannot change while a call reads it "
                   "(change it after " +
                   reader + " returns)");
}

}  // namespace hoplab::lua
