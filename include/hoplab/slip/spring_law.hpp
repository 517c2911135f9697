#pragma once
// The spring law of a model's leg, one parameter value shared by SLIP, SLIPic and the simulated
// leg: linear with stiffness k (eq. 1), or kinematically rectified (eq. 13-14), two segments of
// length s_seg with a linear torsion spring c_rot in the knee. stance_spring() is the one place
// that turns a law and a commanded stiffness into the LegSpring of a stance, so every model uses
// the same spring for the same command.
#include <nlohmann/json.hpp>
#include <optional>

#include "hoplab/core/parameter_table.hpp"
#include "hoplab/slip/spring.hpp"

namespace hoplab {

struct SpringLaw {
  SpringKind kind = SpringKind::linear;
  // N/m: the stiffness (linear), or the stiffness at rest at the touchdown length (rectified,
  // when c_rot is not given).
  double k = 4000;
  double s_seg = 0.2;           // m, segment length (rectified)
  std::optional<double> c_rot;  // N m/rad, knee stiffness (rectified); unset: from k
};

// k, spring, s_seg, c_rot.
template <>
const ParameterTable<SpringLaw>& parameter_table<SpringLaw>();

// The table's rules, and rectified: s_seg > l0 / 2 (a bent knee at the touchdown length l0) and
// c_rot > 0 when given. Throws InputError naming the field.
void validate(const SpringLaw& law, double l0);
// The law's stiffness at rest at the touchdown length l0 (N/m): k, or that of c_rot.
double stiffness_at_rest(const SpringLaw& law, double l0);
// The knee stiffness (N m/rad) of a rectified law whose stiffness at rest at l0 is k.
double knee_stiffness(const SpringLaw& law, double l0, double k);
// The spring of a stance with rest length l0 and stiffness at rest k (N/m): linear k, or the
// rectified law with c_rot = knee_stiffness(law, l0, k). SLIPic's pre-compression then moves the
// rest length and keeps c_rot (LegSpring::with_rest_length).
LegSpring stance_spring(const SpringLaw& law, double l0, double k);
// Adds k (the stiffness at rest), spring, and for the rectified law s_seg and c_rot to `j`.
void add_to_json(const SpringLaw& law, double l0, nlohmann::json& j);
const char* spring_name(SpringKind spring);

}  // namespace hoplab
