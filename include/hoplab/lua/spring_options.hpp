#pragma once
// The spring-law, integrator and edge options that the models share: k=,
// spring="linear"|"rectified", c_rot=, s_seg=, integrator="odeint"|"cvode", rtol=, atol=,
// foot_radius=, edge_contact="fail"|"allow".
#include "hoplab/lua/args.hpp"
#include "hoplab/slip/slip_params.hpp"

namespace hoplab::lua {

// k=, spring=, s_seg=, c_rot= (hop.slip, hop.slipic, hop.legsim)
inline SpringLaw read_spring_law(Options& options) {
  SpringLaw law;
  law.k = options.number("k", law.k);
  law.kind = options.choice("spring", "linear", {"linear", "rectified"}) == "linear"
                 ? SpringKind::linear
                 : SpringKind::rectified;
  law.s_seg = options.number("s_seg", law.s_seg);
  law.c_rot = options.number("c_rot");
  return law;
}

// integrator=, rtol=, atol= (hop.slip, hop.slipic)
inline StanceSettings read_stance_settings(Options& options) {
  StanceSettings settings;
  settings.integrator = options.choice("integrator", "odeint", {"odeint", "cvode"}) == "odeint"
                            ? StanceIntegratorKind::odeint
                            : StanceIntegratorKind::cvode;
  settings.rtol = options.number("rtol");
  settings.atol = options.number("atol");
  return settings;
}

// foot_radius=1e-3, edge_contact="fail"|"allow" (hop.slip, hop.slipic)
inline EdgeContactRule read_edge_rule(Options& options) {
  EdgeContactRule rule;
  rule.foot_radius = options.number("foot_radius", rule.foot_radius);
  rule.allow_edge_contact = options.choice("edge_contact", "fail", {"fail", "allow"}) == "allow";
  return rule;
}

}  // namespace hoplab::lua
