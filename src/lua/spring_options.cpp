#include "spring_options.hpp"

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

std::vector<Param> edge_rule_params() {
  return {
      number("foot_radius", "m", "1e-3",
             "radius of the foot: a touchdown within it of a step edge, or on a riser, is "
             "edge_contact",
             Rule::open_closed(0, 0.05)),
      choice("edge_contact", "fail", {"fail", "allow"},
             "fail: a touchdown at a step edge or on a riser ends the step with edge_contact; "
             "allow: the point foot stands anywhere"),
  };
}

std::vector<Param> hybrid_model_params() {
  std::vector<Param> params;
  for (auto group : {spring_law_params(), integrator_params(), edge_rule_params()})
    params.insert(params.end(), group.begin(), group.end());
  params.push_back(terrain_param("0", "the default ground of every call"));
  return params;
}

SpringLaw read_spring_law(Options& options) {
  SpringLaw law;
  law.k = options.number("k");
  law.kind = options.choice("spring") == "linear" ? SpringKind::linear : SpringKind::rectified;
  law.s_seg = options.number("s_seg");
  law.c_rot = options.optional_number("c_rot");
  return law;
}

StanceSettings read_stance_settings(Options& options) {
  StanceSettings settings;
  settings.integrator = options.choice("integrator") == "odeint" ? StanceIntegratorKind::odeint
                                                                 : StanceIntegratorKind::cvode;
  settings.rtol = options.optional_number("rtol");
  settings.atol = options.optional_number("atol");
  return settings;
}

EdgeContactRule read_edge_rule(Options& options) {
  EdgeContactRule rule;
  rule.foot_radius = options.number("foot_radius");
  rule.allow_edge_contact = options.choice("edge_contact") == "allow";
  return rule;
}

}  // namespace hoplab::lua
