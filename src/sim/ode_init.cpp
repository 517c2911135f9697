#include "hoplab/sim/ode_init.hpp"

#include <ode/ode.h>

#include <mutex>
#include <stdexcept>

namespace hoplab {

void ensure_ode_ready() {
  static std::once_flag init;
  std::call_once(init, [] {
    if (!dInitODE2(0)) throw std::runtime_error("ODE: dInitODE2 failed");
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    if (!dAllocateODEDataForThread(dAllocateMaskAll))
      throw std::runtime_error("ODE: dAllocateODEDataForThread failed");
    thread_ready = true;
  }
}

}  // namespace hoplab
