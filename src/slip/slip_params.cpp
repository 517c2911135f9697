#include "hoplab/slip/slip_params.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {
void check_tolerance(const char* name, const std::optional<double>& value) {
  if (!value) return;
  require_positive(name, *value);
  if (*value >= 1e-2) throw InputError(name, "< 0.01", format_number(*value));
}
}  // namespace

double default_rtol(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? 1e-11 : 1e-13;
}
double default_atol(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? 1e-11 : 1e-13;
}

void validate(const SlipParams& p) {
  require_positive("m", p.m);
  require_positive("k", p.k);
  require_positive("l0", p.l0);
  require_positive("g", p.g);
  if (p.spring == SpringKind::rectified) {
    require_positive("s_seg", p.s_seg);
    if (!(p.l0 < 2 * p.s_seg))
      throw InputError("s_seg", "> l0 / 2 = " + format_number(p.l0 / 2) + " (a bent knee)",
                       format_number(p.s_seg));
    if (p.c_rot) require_positive("c_rot", *p.c_rot);
  }
  check_tolerance("rtol", p.rtol);
  check_tolerance("atol", p.atol);
}

LegSpring make_spring(const SlipParams& p, double k) {
  if (p.spring == SpringKind::linear) return LegSpring::linear(k, p.l0);
  // c_rot scaled so that the stiffness at rest, c_rot / (s_seg^2 sin^2(phi0/2)), equals k.
  double unit = LegSpring::rectified(1.0, p.s_seg, p.l0).stiffness_at_rest();
  return LegSpring::rectified(k / unit, p.s_seg, p.l0);
}

double model_stiffness(const SlipParams& p) {
  if (p.spring == SpringKind::rectified && p.c_rot)
    return LegSpring::rectified(*p.c_rot, p.s_seg, p.l0).stiffness_at_rest();
  return p.k;
}

const char* integrator_name(StanceIntegratorKind integrator) {
  return integrator == StanceIntegratorKind::odeint ? "odeint" : "cvode";
}

const char* spring_name(SpringKind spring) {
  return spring == SpringKind::linear ? "linear" : "rectified";
}

nlohmann::json to_json(const SlipParams& p) {
  nlohmann::json j = {{"model", "slip"},
                      {"m", p.m},
                      {"k", model_stiffness(p)},
                      {"l0", p.l0},
                      {"g", p.g},
                      {"spring", spring_name(p.spring)},
                      {"integrator", integrator_name(p.integrator)},
                      {"rtol", p.rtol.value_or(default_rtol(p.integrator))},
                      {"atol", p.atol.value_or(default_atol(p.integrator))}};
  if (p.spring == SpringKind::rectified) {
    j["s_seg"] = p.s_seg;
    double unit = LegSpring::rectified(1.0, p.s_seg, p.l0).stiffness_at_rest();
    j["c_rot"] = p.c_rot.value_or(p.k / unit);
  }
  return j;
}

}  // namespace hoplab
