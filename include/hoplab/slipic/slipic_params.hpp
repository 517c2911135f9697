#pragma once
// Parameters of SLIPic, the SLIP with impact compensation (paper sec. II.G): the articulated
// leg whose impact map resets the CoG velocity at touchdown, and the SLIP spring that the leg's
// CoG follows in stance. Plain struct; validate() throws InputError(parameter, ...).
#include <nlohmann/json.hpp>

#include "hoplab/leg/params.hpp"
#include "hoplab/slip/slip_params.hpp"

namespace hoplab {

struct SlipicParams {
  LegParams leg;     // the CoG mass m is leg.total_mass()
  double l0 = 0.30;  // m, touchdown length l0- (CoG to foot); the stance rest length is l0+
  double g = kStandardGravity;
  // The stance spring at l0- (linear k, or the stiffness at l0- when rectified). Rectified
  // (eq. 13-14): c_rot stays that of the touchdown length, and the pre-compression turns the
  // knee's rest flexion (l0+ < 2 s_seg).
  SpringLaw spring;
  StanceSettings stance;
  EdgeContactRule edge;
  // m: a commanded energy (dE > 0) is refused when its rest length l0+ would come closer than
  // this to the stretched leg's reach, where eq. 12's torques grow without bound.
  double reach_margin = 0.005;
};

// l0, g, reach_margin, then those of the spring law, the stance settings and the edge rule (the
// leg is a hop.Leg, read as one value).
template <>
const ParameterTable<SlipicParams>& parameter_table<SlipicParams>();

// The leg (hop.leg errors), the SLIP part, l0 strictly inside the leg's reach, and a reach
// margin in [0, reach - l0).
void validate(const SlipicParams& params);
// The SLIP of the same mass, spring and touchdown length: SLIPic's stance before the
// pre-compression, and the model that SLIPic equals when the segments are massless.
SlipParams equivalent_slip(const SlipicParams& params);
nlohmann::json to_json(const SlipicParams& params);

}  // namespace hoplab
