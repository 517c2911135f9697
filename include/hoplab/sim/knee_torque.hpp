#pragma once
// Knee torque against knee deflection over one stance (paper Fig. 5): how much the loading and
// unloading branches enclose (hysteresis), and the straight line that fits the curve.
#include "hoplab/core/trace.hpp"

namespace hoplab {

struct KneeTorqueCurve {
  int rows = 0;                // stance rows used
  double stored_work = 0.0;    // |integral of tau d(deflection)| along the loading branch (J)
  double enclosed_area = 0.0;  // |integral of (tau_load - tau_unload)| over the shared range (J)
  double hysteresis = 0.0;     // enclosed_area / stored_work
  double stiffness = 0.0;      // slope of the least-squares line tau = c deflection + b (N m/rad)
  double offset = 0.0;         // b (N m)
  double r_squared = 0.0;      // coefficient of determination of that line
};

// From the stance rows (phase 1) of `hop` in a legsim trace (columns hop, phase,
// knee_deflection, tau_knee). The loading branch runs from touchdown to the extreme deflection
// on the side of the mid-stance deflection, the unloading branch from there to lift-off. Throws
// InputError when the hop has fewer than 3 stance rows, a NaN or infinite deflection or torque,
// or a deflection that does not vary (no line can be fitted).
KneeTorqueCurve knee_torque_curve(const Trace& trace, int hop);

}  // namespace hoplab
