#include "sigint.hpp"

#include <atomic>
#include <csignal>

#include "hoplab/core/interrupt.hpp"

namespace hoplab::python {
namespace {

std::atomic<int> hoplab_calls{0};
static_assert(std::atomic<int>::is_always_lock_free, "signal handler needs a lock-free counter");
struct sigaction python_action;  // the handler before ours (Python's)

extern "C" void forward_sigint(int signal, siginfo_t* info, void* context) {
  if (hoplab_calls.load(std::memory_order_relaxed) > 0) {
    request_interrupt();
  } else if (python_action.sa_flags & SA_SIGINFO) {
    python_action.sa_sigaction(signal, info, context);
  } else if (python_action.sa_handler == SIG_DFL) {  // as if we were not here: end the process
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  } else if (python_action.sa_handler != SIG_IGN) {
    python_action.sa_handler(signal);
  }
}

}  // namespace

void install_sigint_forwarder() {
  sigaction(SIGINT, nullptr, &python_action);
  if (!(python_action.sa_flags & SA_SIGINFO) && python_action.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_sigaction = forward_sigint;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_SIGINFO;
  sigaction(SIGINT, &action, nullptr);
}

SigintToHoplab::SigintToHoplab() {
  hoplab_calls.fetch_add(1, std::memory_order_relaxed);
}

SigintToHoplab::~SigintToHoplab() {
  hoplab_calls.fetch_sub(1, std::memory_order_relaxed);
}

}  // namespace hoplab::python
