#pragma once
// Parameters of SLIPic, the SLIP with impact compensation (paper sec. II.G): the articulated
// leg whose impact map resets the CoG velocity at touchdown, and the SLIP spring that the leg's
// CoG follows in stance. Plain struct; validate() throws InputError(parameter, ...).
#include <nlohmann/json.hpp>
#include <optional>

#include "hoplab/leg/params.hpp"
#include "hoplab/slip/slip_params.hpp"

namespace hoplab {

struct SlipicParams {
  LegParams leg;     // the CoG mass m is leg.total_mass()
  double k = 4000;   // N/m, stance stiffness (linear; the stiffness at l0 when rectified)
  double l0 = 0.30;  // m, touchdown length l0- (CoG to foot); the stance rest length is l0+
  double g = 9.81;   // m/s^2
  // Spring law and integrator, as in SlipParams. Rectified (eq. 13-14): c_rot stays that of the
  // touchdown length, and the pre-compression turns the knee's rest flexion (l0+ < 2 s_seg).
  SpringKind spring = SpringKind::linear;
  double s_seg = 0.2;           // m
  std::optional<double> c_rot;  // N m/rad; unset: the stiffness at l0 equals k
  StanceIntegratorKind integrator = StanceIntegratorKind::odeint;
  std::optional<double> rtol, atol;
};

// The leg (hop.leg errors), the SLIP part, and l0 strictly inside the leg's reach.
void validate(const SlipicParams& params);
// The SLIP of the same mass, spring and touchdown length: SLIPic's stance before the
// pre-compression, and the model that SLIPic equals when the segments are massless.
SlipParams equivalent_slip(const SlipicParams& params);
nlohmann::json to_json(const SlipicParams& params);

}  // namespace hoplab
