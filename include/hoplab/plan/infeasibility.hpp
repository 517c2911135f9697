#pragma once
// Why a hop has no plan: the constraint that has no solution, in numbers. The dead-beat planner
// throws InfeasibleHop (an InputError, so a run ends at that hop with failure "infeasible" and
// this message as its reason; the hop's record carries the numbers).
//   reach:    no control of the searched range completes the hop (the leg cannot reach the
//             ground, falls, ...: the models' failure of the last control tried);
//   height:   the target apex height lies outside the apex heights the controls reach;
//   foothold: the target is reachable, but every control that reaches it (within the
//             tolerances) touches down within foothold_margin of a step edge or on one.
// Beside the constraint, the tolerances that would have given a plan (searched up to 1 m of
// height and 1 m/s of speed), and the friction ratio the exact plans need at touchdown.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/core/errors.hpp"

namespace hoplab {

struct Infeasibility {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  std::string constraint;                           // "reach", "height" or "foothold"
  std::string message;                              // the whole explanation, as the error says it
  double apex_min = kUnknown, apex_max = kUnknown;  // m, reachable apex heights
  double foothold_min = kUnknown, foothold_max = kUnknown;  // m, reachable footholds
  // m, the parts of [foothold_min, foothold_max] closer than foothold_margin to a step edge
  std::vector<std::pair<double, double>> blocked;
  double y_tolerance_needed = kUnknown;   // m, the least that gives a plan (NaN: none found)
  double vx_tolerance_needed = kUnknown;  // m/s, likewise
  // |Fx / Fy| at touchdown of the exact plans (a spring along the leg: tan alpha), the largest
  double friction_ratio = kUnknown;
};

class InfeasibleHop : public InputError {
 public:
  explicit InfeasibleHop(Infeasibility infeasibility)
      : InputError(infeasibility.message), infeasibility_(std::move(infeasibility)) {}
  const Infeasibility& infeasibility() const { return infeasibility_; }

 private:
  Infeasibility infeasibility_;
};

}  // namespace hoplab
