#pragma once
// ODE library setup: dInitODE2(0) once per process (never closed while it runs) and ODE's
// per-thread collision data for the calling thread.

namespace hoplab {

void ensure_ode_ready();

}  // namespace hoplab
