#include "hoplab/sim/sim_params.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {
namespace {}  // namespace

void validate(const LegSimParams& p) {
  // The leg, k, l0 within reach, g and the spring law: those of its SLIPic model.
  validate(equivalent_slipic(p));
  require_finite("dt", p.dt);
  if (!(p.dt > 0 && p.dt <= 1e-2)) throw InputError("dt", "in (0, 0.01]", format_number(p.dt));
  require_nonnegative("mu", p.mu);
  require_positive("foot_radius", p.foot_radius);
  if (!(p.foot_radius <= 0.05))
    throw InputError("foot_radius", "<= 0.05", format_number(p.foot_radius));
  require_positive("flight_bandwidth", p.flight_bandwidth);
  require_nonnegative("trace_dt", p.trace_dt);
  require_positive("flight_horizon", p.flight_horizon);
}

double knee_stiffness(const LegSimParams& p) {
  // Stiffness at rest of eq. 14 is c_rot / (s_seg^2 sin^2(phi(l0) / 2)).
  return p.c_rot.value_or(p.k / LegSpring::rectified(1.0, p.s_seg, p.l0).stiffness_at_rest());
}

LegSpring make_stance_spring(const LegSimParams& p, double rest, double k) {
  if (p.spring == SpringKind::linear) return LegSpring::linear(k, rest);
  return LegSpring::rectified(knee_stiffness(p) * k / p.k, p.s_seg, rest);
}

SlipicParams equivalent_slipic(const LegSimParams& p) {
  SlipicParams s;
  s.leg = p.leg;
  s.k = p.k;
  s.l0 = p.l0;
  s.g = p.g;
  s.spring = p.spring;
  s.s_seg = p.s_seg;
  s.c_rot = p.c_rot;
  return s;
}

nlohmann::json to_json(const LegSimParams& p) {
  nlohmann::json j = {{"model", "legsim"},
                      {"leg", to_json(p.leg)},
                      {"k", p.k},
                      {"l0", p.l0},
                      {"g", p.g},
                      {"dt", p.dt},
                      {"mu", p.mu},
                      {"spring", p.spring == SpringKind::linear ? "linear" : "rectified"},
                      {"foot_radius", p.foot_radius},
                      {"flight_bandwidth", p.flight_bandwidth},
                      {"trace_dt", p.trace_dt},
                      {"flight_horizon", p.flight_horizon},
                      {"integrator", "ODE dWorldStep"}};
  if (p.spring == SpringKind::rectified) {
    j["s_seg"] = p.s_seg;
    j["c_rot"] = knee_stiffness(p);
  }
  return j;
}

}  // namespace hoplab
