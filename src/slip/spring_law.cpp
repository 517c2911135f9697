#include "hoplab/slip/spring_law.hpp"

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"

namespace hoplab {

template <>
const ParameterTable<SpringLaw>& parameter_table<SpringLaw>() {
  static const ParameterTable<SpringLaw> table = {
      number_field("k", &SpringLaw::k, "N/m", rules::stiffness(),
                   "leg stiffness (the stiffness at rest when rectified)"),
      choice_field("spring", &SpringLaw::kind, {"linear", "rectified"},
                   "the leg's force law: linear (eq. 1) or a knee torsion spring seen along the "
                   "leg (eq. 13-14)"),
      number_field("s_seg", &SpringLaw::s_seg, "m", rules::length(),
                   "segment length of the rectified law's two-segment leg"),
      optional_field("c_rot", &SpringLaw::c_rot, "N m/rad", rules::stiffness(),
                     "stiffness at rest = k", "knee torsion stiffness of the rectified law"),
  };
  return table;
}

void validate(const SpringLaw& law, double l0) {
  check_fields(parameter_table<SpringLaw>(), law);
  if (law.kind == SpringKind::linear) return;
  if (!(l0 < 2 * law.s_seg))
    throw InputError("s_seg", "> l0 / 2 = " + format_number(l0 / 2) + " (a bent knee)",
                     format_number(law.s_seg));
}

double stiffness_at_rest(const SpringLaw& law, double l0) {
  if (law.kind == SpringKind::rectified && law.c_rot)
    return LegSpring::rectified(*law.c_rot, law.s_seg, l0).stiffness_at_rest();
  return law.k;
}

double knee_stiffness(const SpringLaw& law, double l0, double k) {
  return k * LegSpring::rectified_lever_squared(law.s_seg, l0);
}

LegSpring stance_spring(const SpringLaw& law, double l0, double k) {
  if (law.kind == SpringKind::linear) return LegSpring::linear(k, l0);
  return LegSpring::rectified(knee_stiffness(law, l0, k), law.s_seg, l0);
}

void add_to_json(const SpringLaw& law, double l0, nlohmann::json& j) {
  j["k"] = stiffness_at_rest(law, l0);
  j["spring"] = spring_name(law.kind);
  if (law.kind == SpringKind::linear) return;
  j["s_seg"] = law.s_seg;
  j["c_rot"] = law.c_rot.value_or(knee_stiffness(law, l0, law.k));
}

const char* spring_name(SpringKind spring) {
  return spring == SpringKind::linear ? "linear" : "rectified";
}

}  // namespace hoplab
