// Fuzz target: callbacks that mutate what C++ is reading (issue 27). The input bytes choose a
// host call (hop.plot, hop.view, hop.animate, hop.map, a run, trace methods, each with a
// callback or a metamethod) and the actions its callback takes (pushes to the traces it reads,
// options tables cleared, objects dropped and collected, errors, coroutines, nested host
// calls); the generated Lua runs in the sandbox of fuzz_lua (lua_sandbox.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "lua_sandbox.hpp"

namespace {

// The input as a stream of choices; 0 once it is used up.
class Choices {
 public:
  Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t pick(std::size_t n) { return at_ < size_ ? data_[at_++] % n : 0; }
  bool done() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// A call into hoplab; CB marks where its callback calls mutate().
constexpr const char* kHosts[] = {
    "hop.plot{trace = tr, y = 'y', out = 'a.svg', where = function(r) CB return true end}",
    "hop.plot{trace = tr, y = 'y', out = 'b.svg', label = setmetatable({}, {__index = "
    "function(t, k) CB return 'L' end})}",
    "hop.plot{trace = tr, y = 'y', out = 'c.svg', xrange = setmetatable({}, {__index = "
    "function(t, i) CB return i end})}",
    "hop.plot{trace = tr, y = setmetatable({'y'}, {__index = function(t, i) CB return 'x' end, "
    "__len = function() CB return 3 end}), out = 'd.svg'}",
    "hop.plot{trace = tr, x = 't', y = 'y', kind = 'image', color = 'x', out = 'i.svg', "
    "where = function(r) CB return true end}",
    "hop.trace{columns = {'t'}, data = {t = setmetatable({1, 2}, {__len = function() CB "
    "return 1e9 end, __index = function() CB return 0 end})}}",
    "tr:csv('p.csv', {parameters = setmetatable({seed = 7}, {__pairs = function(t) CB "
    "return next, t end})})",
    "tr:push(setmetatable({}, {__index = function(t, k) CB return 1 end}))",
    "hop.map{n = 3, progress = false, fn = function(i) CB return {v = i} end}",
    "run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 1, terrain = "
    "function(x) CB return 0 end}",
    "run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, steps = 1, alpha = function() CB "
    "return 0.42 end}",
    "hop.view{trace = sw, x = 'alpha', y = 'k', color = 'y', out = 'm.html', run = "
    "function(row) CB return run end}",
    "hop.animate{run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 1, "
    "terrain = function(x) CB return 0 end}, out = 'r.svg'}",
    "if run then hop.animate{run = run, out = 's.svg'} end",
    "opts = {trace = tr, y = 'y', out = 'o.svg', where = function(r) CB return true end} "
    "hop.plot(opts)",
    "hop.sweep{model = hop.slip{terrain = function(x) CB return 0 end}, alpha = 0.42, E = 35, "
    "y = {0.5, 0.6}, progress = false}",
};
constexpr std::size_t kHostCount = sizeof kHosts / sizeof kHosts[0];

// What a callback does; NEST is a nested host call.
constexpr const char* kActions[] = {
    "tr:push{1, 1, 1}",
    "for i = 1, 64 do tr:push{i, i, i} end",
    "tr:push(setmetatable({}, {__index = function() tr:push{2, 2, 2} return 2 end}))",
    "collectgarbage()",
    "error('mutate')",
    "tr = hop.trace{columns = {'t', 'x', 'y'}, data = {t = {0}, x = {0}, y = {0}}}",
    "for k in pairs(opts) do opts[k] = nil end",
    "opts.y = 'x' opts.where = nil opts.trace = nil",
    "tr:csv('m.csv')",
    "coroutine.wrap(function() tr:push{3, 3, 3} coroutine.yield() end)()",
    "NEST",
    "if run then run.trace = nil end collectgarbage()",
    "if run and run.trace then run.trace:push(run.trace:row(1)) end",
    "sw:push{0.5, 3, 1}",
    "setmetatable(opts, {__index = function() tr:push{1, 1, 1} end})",
    "if run then run.hops = nil run.ok = 'no' end",
    "do return end",
};
constexpr std::size_t kActionCount = sizeof kActions / sizeof kActions[0];

std::string host(Choices& choices, int depth);

// The body of a callback: up to four actions, each guarded so a nested one cannot recurse
// without end.
std::string callback(Choices& choices, int depth) {
  std::string body = "depth = depth + 1 if depth < 40 then ";
  const std::size_t n = choices.pick(4) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string action = kActions[choices.pick(kActionCount)];
    body += action == "NEST" ? (depth < 3 ? "pcall(function() " + host(choices, depth + 1) + " end)"
                                          : std::string("collectgarbage()"))
                             : action;
    body += " ";
  }
  return body + "end depth = depth - 1";
}

std::string host(Choices& choices, int depth) {
  std::string call = kHosts[choices.pick(kHostCount)];
  for (std::size_t at; (at = call.find("CB")) != std::string::npos;)
    call.replace(at, 2, callback(choices, depth));
  return call;
}

std::string program(Choices& choices) {
  std::string text =
      "local tr = hop.trace{columns = {'t', 'x', 'y'}, data = {t = {0, 1, 2, 3}, "
      "x = {0, 1, 0, 1}, y = {1, 2, 1, 2}}}\n"
      "local sw = hop.trace{columns = {'alpha', 'k', 'y'}, data = {alpha = {0.3, 0.3, 0.4, "
      "0.4}, k = {1, 2, 1, 2}, y = {1, 1, 1, 1}}}\n"
      "local opts, run, depth = {}, nil, 0\n";
  for (int call = 0; call < 3 && !choices.done(); ++call)
    text += "pcall(function() " + host(choices, 0) + " end)\n";
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hoplab::fuzz::init_sandbox("callbacks");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Choices choices(data, size);
  const std::string text = program(choices);
  hoplab::fuzz::run_sandboxed(text.data(), text.size());
  return 0;
}
