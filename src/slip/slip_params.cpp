#include "hoplab/slip/slip_params.hpp"

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"

namespace hoplab {

template <>
const ParameterTable<StanceSettings>& parameter_table<StanceSettings>() {
  static const ParameterTable<StanceSettings> table = {
      choice_field("integrator", &StanceSettings::integrator, {"odeint", "cvode"},
                   "stance integrator: Boost.Odeint RKF78 (fast) or SUNDIALS CVODE (reference)"),
      optional_field("rtol", &StanceSettings::rtol, "", rules::tolerance(), "the integrator's",
                     "relative tolerance of stance integration"),
      optional_field("atol", &StanceSettings::atol, "", rules::tolerance(), "the integrator's",
                     "absolute tolerance of stance integration"),
  };
  return table;
}

template <>
const ParameterTable<EdgeContactRule>& parameter_table<EdgeContactRule>() {
  static const ParameterTable<EdgeContactRule> table = {
      number_field("foot_radius", &EdgeContactRule::foot_radius, "m", Rule::open_closed(0, 0.05),
                   "radius of the foot: a touchdown within it of a step edge, or on a riser, is "
                   "edge_contact"),
      choice_field("edge_contact", &EdgeContactRule::allow_edge_contact, {"fail", "allow"},
                   "fail: a touchdown at a step edge or on a riser ends the step with "
                   "edge_contact; allow: the point foot stands anywhere"),
  };
  return table;
}

template <>
const ParameterTable<SlipParams>& parameter_table<SlipParams>() {
  static const ParameterTable<SlipParams> table = [] {
    ParameterTable<SlipParams> t = {
        number_field("m", &SlipParams::m, "kg", rules::mass(), "body mass"),
        number_field("l0", &SlipParams::l0, "m", rules::length(),
                     "rest length of the leg (= touchdown length)"),
        number_field("g", &SlipParams::g, "m/s^2", rules::gravity(), "gravity"),
    };
    append_fields(t, &SlipParams::spring, parameter_table<SpringLaw>());
    append_fields(t, &SlipParams::stance, parameter_table<StanceSettings>());
    append_fields(t, &SlipParams::edge, parameter_table<EdgeContactRule>());
    return t;
  }();
  return table;
}

double default_rtol(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? 1e-11 : 1e-13;
}
double default_atol(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? 1e-11 : 1e-13;
}

void validate(const StanceSettings& s) {
  check_fields(parameter_table<StanceSettings>(), s);
}

void validate(const EdgeContactRule& rule) {
  check_fields(parameter_table<EdgeContactRule>(), rule);
}

void validate(const SlipParams& p) {
  check_fields(parameter_table<SlipParams>(), p);
  validate(p.spring, p.l0);
}

void add_to_json(const StanceSettings& s, nlohmann::json& j) {
  add_fields_to_json(parameter_table<StanceSettings>(), s, j);
  j["rtol"] = s.rtol.value_or(default_rtol(s.integrator));
  j["atol"] = s.atol.value_or(default_atol(s.integrator));
}

void add_to_json(const EdgeContactRule& rule, nlohmann::json& j) {
  add_fields_to_json(parameter_table<EdgeContactRule>(), rule, j);
}

nlohmann::json to_json(const SlipParams& p) {
  nlohmann::json j = {{"model", "slip"}, {"m", p.m}, {"l0", p.l0}, {"g", p.g}};
  add_to_json(p.spring, p.l0, j);
  add_to_json(p.stance, j);
  add_to_json(p.edge, j);
  return j;
}

}  // namespace hoplab
