#pragma once
// The spring-law, integrator and edge options that the models share: k=,
// spring="linear"|"rectified", c_rot=, s_seg=, integrator="odeint"|"cvode", rtol=, atol=,
// foot_radius=, edge_contact="fail"|"allow".
#include <vector>

#include "hoplab/lua/args.hpp"
#include "hoplab/slip/slip_params.hpp"

namespace hoplab::lua {

// spring, s_seg, c_rot (hop.slip, hop.slipic, hop.legsim; each declares its own k)
std::vector<Param> spring_law_params();
// integrator, rtol, atol (hop.slip, hop.slipic)
std::vector<Param> integrator_params();
// foot_radius, edge_contact (hop.slip, hop.slipic)
std::vector<Param> edge_rule_params();

// k=, spring=, s_seg=, c_rot=
SpringLaw read_spring_law(Options& options);
// integrator=, rtol=, atol=
StanceSettings read_stance_settings(Options& options);
// foot_radius=, edge_contact=
EdgeContactRule read_edge_rule(Options& options);

}  // namespace hoplab::lua
