#include "hoplab/sim/sim_params.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {
namespace {

constexpr const char* kFunction = "hop.legsim";

nlohmann::json segment_json(const Segment& s) {
  return {{"mass", s.mass}, {"length", s.length}, {"com", s.com}, {"inertia", s.inertia}};
}

}  // namespace

void validate(const LegSimParams& p) {
  validate(p.leg);
  require_positive(kFunction, "k", p.k);
  require_positive(kFunction, "g", p.g);
  require_finite(kFunction, "dt", p.dt);
  if (!(p.dt > 0 && p.dt <= 1e-2))
    throw InputError(kFunction, "dt", "in (0, 0.01]", format_number(p.dt));
  require_positive(kFunction, "l0", p.l0);
  const LegLengthRange range = leg_length_range(p.leg);
  if (!(p.l0 > range.l_min && p.l0 < range.l_max))
    throw InputError(kFunction, "l0",
                     "within (" + format_number(range.l_min) + ", " + format_number(range.l_max) +
                         ") (reachable by the leg, knee bent)",
                     format_number(p.l0));
  require_nonnegative(kFunction, "mu", p.mu);
  if (p.spring == SpringKind::rectified) {
    require_positive(kFunction, "s_seg", p.s_seg);
    if (!(p.l0 < 2 * p.s_seg))
      throw InputError(kFunction, "s_seg",
                       "> l0 / 2 = " + format_number(p.l0 / 2) + " (a bent knee)",
                       format_number(p.s_seg));
    if (p.c_rot) require_positive(kFunction, "c_rot", *p.c_rot);
  }
  require_positive(kFunction, "foot_radius", p.foot_radius);
  if (!(p.foot_radius <= 0.05))
    throw InputError(kFunction, "foot_radius", "<= 0.05", format_number(p.foot_radius));
  require_positive(kFunction, "flight_bandwidth", p.flight_bandwidth);
  require_nonnegative(kFunction, "trace_dt", p.trace_dt);
  require_positive(kFunction, "flight_horizon", p.flight_horizon);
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
                      {"leg",
                       {{"body_mass", p.leg.body_mass},
                        {"thigh", segment_json(p.leg.thigh)},
                        {"shank", segment_json(p.leg.shank)},
                        {"knee", knee_name(p.leg.knee)},
                        {"total_mass", p.leg.total_mass()}}},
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
