#pragma once
// Parameters of the analytic planar articulated leg (paper sec. II.C, Fig. 1b/1c) and the
// fixed-size Eigen types its functions use.
//
// Model: a main body that translates in the x-y plane with fixed pitch, the hip at its CoM; a
// rigid thigh and a rigid shank; the foot is a point at the end of the shank.
//
// Generalized coordinates q = [x_body, y_body, phi_hip, phi_knee] (m, m, rad, rad):
//   x_body, y_body  position of the hip (= main-body CoM), x forward, y up.
//   phi_hip         thigh angle from the downward vertical, positive counter-clockwise about +z:
//                   phi_hip > 0 puts the knee ahead of the hip (+x).
//   phi_knee        shank angle relative to the thigh, positive counter-clockwise; 0 = stretched.
//                   Forward knee (Fig. 1c): knee ahead of the hip-foot line, phi_knee < 0.
//                   Backward knee (Fig. 1b): knee behind it, phi_knee > 0.
// The inner knee angle of the paper is pi - |phi_knee| (pi = stretched).
// Actuated joints: tau = [tau_hip, tau_knee]; tau_hip acts between body and thigh, tau_knee
// between thigh and shank (both positive counter-clockwise on the distal body).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "hoplab/core/parameter_table.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/core/units.hpp"  // kStandardGravity

namespace hoplab {

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;
using Mat4 = Eigen::Matrix4d;
using Mat24 = Eigen::Matrix<double, 2, 4>;
using Mat42 = Eigen::Matrix<double, 4, 2>;

// Physical bounds of the leg's inputs (posture, impact and control functions), far beyond any
// legged robot or animal, so no product in M, b, g or the impact map can overflow to NaN.
inline constexpr double kMaxLegSpeed = 1e3;            // m/s of the CoG or body, rad/s of a joint
inline constexpr double kMaxLegGravity = kMaxGravity;  // m/s^2 (rules::gravity)
inline constexpr double kMaxLegForce = 1e7;            // N, a leg force on the CoG

enum class Knee { forward, backward };
const char* knee_name(Knee knee);
// "forward" / "backward"; anything else is an InputError of hop.leg naming "knee".
Knee knee_from_name(const std::string& name);

struct Segment {
  double mass = 0.0;     // kg
  double length = 0.0;   // m, joint to joint (thigh) or knee to foot point (shank)
  double com = 0.0;      // m, distance of the CoM from the proximal joint along the segment
  double inertia = 0.0;  // kg m^2, about the segment's own CoM
};

// Default: a 5.4 kg series-elastic robot leg with 0.2 m segments (figures.md). The paper does
// not publish its mass distribution; this one follows the usual SEA leg layout: both motors,
// gearboxes and springs sit on the main body (3.6 kg, two thirds of the mass). The thigh
// (1.2 kg) carries the knee transmission (pulleys, belt, bearings) whose weight is near the hip,
// so its CoM is at 0.06 m of 0.2 m; the shank (0.6 kg) is a tube with the knee pulley and a
// rubber foot, CoM at 0.08 m from the knee. Inertias are those of the mass spread along the
// segment, m L^2 / 12. With l0 = 0.30 m (CoG to foot) this gives an inner knee angle of about
// 115 deg and, at the Fig. 2 touchdown with the forward knee, an impact loss of about 10 % of
// the CoG's kinetic energy and l0+ = 0.337 m (paper: about 120 deg, 12 +- 4 %, 0.336 m).
struct LegParams {
  double body_mass = 3.6;
  Segment thigh{1.2, 0.2, 0.06, 0.004};
  Segment shank{0.6, 0.2, 0.08, 0.002};
  Knee knee = Knee::forward;

  double total_mass() const { return body_mass + thigh.mass + shank.mass; }
};

// mass, length, com, inertia
template <>
const ParameterTable<Segment>& parameter_table<Segment>();
// body_mass, knee (the segments are tables of their own: thigh = {...}, shank = {...})
template <>
const ParameterTable<LegParams>& parameter_table<LegParams>();

// Throws InputError etc. on the first bad field: masses and lengths
// positive and finite, com within [0, length], inertia >= 0 and finite, and each segment with
// rotational inertia about its proximal joint (mass com^2 + inertia > 0), which keeps M
// positive definite at every posture.
void validate(const LegParams& params);

// {body_mass, thigh {mass, length, com, inertia}, shank {...}, knee, total_mass}
nlohmann::json to_json(const LegParams& params);
// The leg that to_json wrote (validated); a missing member is an nlohmann::json exception.
LegParams leg_from_json(const nlohmann::json& j);

}  // namespace hoplab
