#pragma once
// Parameters of the articulated leg simulated in ODE under the SLIPic operational space
// controller (paper sec. II.D-G, III.A). Plain struct; validate() throws
// InputError(parameter, ...).
#include <nlohmann/json.hpp>
#include <optional>

#include "hoplab/core/units.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/slip/spring_law.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

struct LegSimParams {
  LegParams leg;
  double l0 = 0.30;  // m, touchdown length l0- (CoG to foot)
  double g = kStandardGravity;
  // The virtual SLIP spring: linear k (eq. 1), or kinematically rectified (eq. 13-14) with
  // segment length s_seg and knee stiffness c_rot (unset: stiffness at rest equal to k at l0).
  SpringLaw spring;
  double dt = 1e-4;           // s, ODE step, in (0, 1e-2]
  double mu = 1.0;            // friction coefficient: stance steps with |F_t| > mu F_n are reported
  double foot_radius = 1e-3;  // m, radius of the foot sphere (its centre is the foot point)
  // Flight joint tracking: natural frequency of the critically damped joint error (rad/s).
  double flight_bandwidth = 40;
  double trace_dt = 1e-3;  // s between trace rows (0: every step); phase changes always get a row
  double flight_horizon = 10;  // s, longest flight before failure no_touchdown
  // N m: the largest stance torque demand (eq. 12) of either joint; beyond it the hop fails with
  // torque_saturated. Unset: no limit (hop records report peak_torque and early_liftoff).
  std::optional<double> max_torque;
};

void validate(const LegSimParams& params);
// The SLIPic model whose CoG motion the controller imposes (same leg, spring, l0, g and foot
// radius; an edge contact fails).
SlipicParams equivalent_slipic(const LegSimParams& params);
nlohmann::json to_json(const LegSimParams& params);

}  // namespace hoplab
