#pragma once
// Ctrl-C for the Python module. Installing a SIGINT handler around every call (as Runtime::call
// does around a script) costs three system calls per call, more than a SLIP step; so the module
// installs one handler at import that forwards to Python's own (KeyboardInterrupt) except while a
// hoplab call runs on the main thread, when it flags the interrupt that hoplab's loops poll and
// Lua's hook raises (core/interrupt.hpp). A handler set later with signal.signal replaces it:
// then a Ctrl-C waits for the running hoplab call to end and Python raises it after.
namespace hoplab::python {

// At import, on the main thread; an ignored SIGINT stays ignored.
void install_sigint_forwarder();

// For the lifetime of the object, Ctrl-C stops hoplab (the calls a main-thread call nests
// through Python callbacks count once each; any count above zero catches it).
class SigintToHoplab {
 public:
  SigintToHoplab();
  ~SigintToHoplab();
  SigintToHoplab(const SigintToHoplab&) = delete;
  SigintToHoplab& operator=(const SigintToHoplab&) = delete;
};

}  // namespace hoplab::python
