#include "hoplab/core/interrupt.hpp"

#include <atomic>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {
std::atomic<bool> interrupt_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "signal handler needs a lock-free flag");
}  // namespace

void request_interrupt() noexcept {
  interrupt_flag.store(true, std::memory_order_relaxed);
}
bool interrupt_requested() noexcept {
  return interrupt_flag.load(std::memory_order_relaxed);
}
void clear_interrupt() noexcept {
  interrupt_flag.store(false, std::memory_order_relaxed);
}
void poll_interrupt() {
  if (interrupt_requested()) throw Interrupted();
}

}  // namespace hoplab
