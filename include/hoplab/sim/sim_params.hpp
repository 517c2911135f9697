#pragma once
// Parameters of the articulated leg simulated in ODE under the SLIPic operational space
// controller (paper sec. II.D-G, III.A). Plain struct; validate() throws
// InputError(parameter, ...).
#include <nlohmann/json.hpp>
#include <optional>

#include "hoplab/leg/params.hpp"
#include "hoplab/slip/spring.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

struct LegSimParams {
  LegParams leg;
  double k = 4000;   // N/m, stiffness of the virtual SLIP spring (at rest, when rectified)
  double l0 = 0.30;  // m, touchdown length l0- (CoG to foot)
  double g = kStandardGravity;
  double dt = 1e-4;  // s, ODE step, in (0, 1e-2]
  double mu = 1.0;   // friction coefficient: stance steps with |F_t| > mu F_n are reported
  // Virtual spring law: linear (eq. 1) or kinematically rectified (eq. 13-14) with segment
  // length s_seg and knee stiffness c_rot (unset: stiffness at rest equal to k at l0).
  SpringKind spring = SpringKind::linear;
  double s_seg = 0.2;           // m
  std::optional<double> c_rot;  // N m/rad
  double foot_radius = 1e-3;    // m, radius of the foot sphere (its centre is the foot point)
  // Flight joint tracking: natural frequency of the critically damped joint error (rad/s).
  double flight_bandwidth = 40;
  double trace_dt = 1e-3;  // s between trace rows (0: every step); phase changes always get a row
  double flight_horizon = 10;  // s, longest flight before failure no_touchdown
};

void validate(const LegSimParams& params);
// Knee torsion stiffness c_rot of the rectified law: params.c_rot, or the one whose stiffness
// at rest length l0 is k.
double knee_stiffness(const LegSimParams& params);
// The virtual spring of a stance with rest length `rest` (l0+) and stiffness k (N/m; for the
// rectified law c_rot is scaled by k / params.k).
LegSpring make_stance_spring(const LegSimParams& params, double rest, double k);
// The SLIPic model whose CoG motion the controller imposes (same leg, spring, l0 and g).
SlipicParams equivalent_slipic(const LegSimParams& params);
nlohmann::json to_json(const LegSimParams& params);

}  // namespace hoplab
