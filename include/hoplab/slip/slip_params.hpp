#pragma once
// Parameters of the SLIP model (paper sec. II.A): point mass on a massless spring leg. Plain
// struct; validate() checks every field and throws InputError(parameter, ...).
#include <nlohmann/json.hpp>
#include <optional>

#include "hoplab/slip/spring.hpp"

namespace hoplab {

enum class StanceIntegratorKind { odeint, cvode };

struct SlipParams {
  double m = 5.4;    // kg
  double k = 4000;   // N/m, leg stiffness (linear spring; stiffness at rest when rectified)
  double l0 = 0.30;  // m, rest (= touchdown) length
  double g = 9.81;   // m/s^2
  SpringKind spring = SpringKind::linear;
  // Rectified spring (eq. 13-14): segment length and knee torsion stiffness. Without c_rot, it is
  // chosen so that the stiffness at rest equals k.
  double s_seg = 0.2;           // m
  std::optional<double> c_rot;  // N m/rad
  StanceIntegratorKind integrator = StanceIntegratorKind::odeint;
  // Stance integration tolerances; unset: the integrator's default (default_rtol/atol).
  std::optional<double> rtol, atol;
};

double default_rtol(StanceIntegratorKind integrator);
double default_atol(StanceIntegratorKind integrator);

// Throws InputError naming the first bad parameter.
void validate(const SlipParams& params);
// The leg spring of a stance with stiffness k (N/m; for the rectified law, the stiffness at
// rest, which scales c_rot).
LegSpring make_spring(const SlipParams& params, double k);
// k of the model: params.k, or the stiffness at rest of the given c_rot when rectified.
double model_stiffness(const SlipParams& params);
nlohmann::json to_json(const SlipParams& params);

const char* integrator_name(StanceIntegratorKind integrator);
const char* spring_name(SpringKind spring);

}  // namespace hoplab
