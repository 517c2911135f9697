#include "hoplab/slip/slip_params.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {
void check_tolerance(const char* name, const std::optional<double>& value) {
  if (!value) return;
  if (!(*value > 1e-15 && *value < 1e-2))
    throw InputError(name, "in (1e-15, 0.01)", format_number(*value));
}
}  // namespace

double default_rtol(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? 1e-11 : 1e-13;
}
double default_atol(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? 1e-11 : 1e-13;
}

void validate(const StanceSettings& s) {
  check_tolerance("rtol", s.rtol);
  check_tolerance("atol", s.atol);
}

void validate(const EdgeContactRule& rule) {
  require_positive("foot_radius", rule.foot_radius);
  if (!(rule.foot_radius <= 0.05))
    throw InputError("foot_radius", "<= 0.05", format_number(rule.foot_radius));
}

void validate(const SlipParams& p) {
  require_positive("m", p.m);
  require_positive("l0", p.l0);
  require_positive("g", p.g);
  validate(p.spring, p.l0);
  validate(p.stance);
  validate(p.edge);
}

const char* integrator_name(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? "odeint" : "cvode";
}

void add_to_json(const StanceSettings& s, nlohmann::json& j) {
  j["integrator"] = integrator_name(s.integrator);
  j["rtol"] = s.rtol.value_or(default_rtol(s.integrator));
  j["atol"] = s.atol.value_or(default_atol(s.integrator));
}

void add_to_json(const EdgeContactRule& rule, nlohmann::json& j) {
  j["foot_radius"] = rule.foot_radius;
  j["edge_contact"] = rule.allow_edge_contact ? "allow" : "fail";
}

nlohmann::json to_json(const SlipParams& p) {
  nlohmann::json j = {{"model", "slip"}, {"m", p.m}, {"l0", p.l0}, {"g", p.g}};
  add_to_json(p.spring, p.l0, j);
  add_to_json(p.stance, j);
  add_to_json(p.edge, j);
  return j;
}

}  // namespace hoplab
