#pragma once
// Cooperative cancellation: the SIGINT handler calls request_interrupt(); long C++ loops call
// poll_interrupt(), which throws Interrupted, so Ctrl-C stops a run without killing the REPL.

namespace hoplab {

void request_interrupt() noexcept;  // async-signal-safe
bool interrupt_requested() noexcept;
void clear_interrupt() noexcept;
void poll_interrupt();  // throws Interrupted when an interrupt is pending

}  // namespace hoplab
