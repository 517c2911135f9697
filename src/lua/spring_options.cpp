#include "hoplab/lua/spring_options.hpp"

namespace hoplab::lua {

std::vector<Param> spring_law_params() {
  return {
      choice("spring", "linear", {"linear", "rectified"},
             "the leg's force law: linear (eq. 1) or a knee torsion spring seen along the leg "
             "(eq. 13-14)"),
      number("s_seg", "m", "0.2", "segment length of the rectified law's two-segment leg",
             Rule::positive()),
      number("c_rot", "N m/rad", "stiffness at rest = k",
             "knee torsion stiffness of the rectified law", Rule::positive()),
  };
}

std::vector<Param> integrator_params() {
  return {
      choice("integrator", "odeint", {"odeint", "cvode"},
             "stance integrator: Boost.Odeint RKF78 (fast) or SUNDIALS CVODE (reference)"),
      number("rtol", "", "the integrator's", "relative tolerance of stance integration",
             Rule::open(0, 0.01)),
      number("atol", "", "the integrator's", "absolute tolerance of stance integration",
             Rule::open(0, 0.01)),
  };
}

}  // namespace hoplab::lua
