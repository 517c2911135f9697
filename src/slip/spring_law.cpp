#include "hoplab/slip/spring_law.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {

void validate(const SpringLaw& law, double l0) {
  require_positive("k", law.k);
  if (law.kind == SpringKind::linear) return;
  require_positive("s_seg", law.s_seg);
  if (!(l0 < 2 * law.s_seg))
    throw InputError("s_seg", "> l0 / 2 = " + format_number(l0 / 2) + " (a bent knee)",
                     format_number(law.s_seg));
  if (law.c_rot) require_positive("c_rot", *law.c_rot);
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
