#pragma once
// The spring-law, integrator and edge options that the models share: k=,
// spring="linear"|"rectified", c_rot=, s_seg=, integrator="odeint"|"cvode", rtol=, atol=,
// foot_radius=, edge_contact="fail"|"allow".
#include <vector>

#include "hoplab/lua/args.hpp"
#include "hoplab/slip/slip_params.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {

// spring, s_seg, c_rot (hop.slip, hop.slipic, hop.legsim; each declares its own k)
std::vector<Param> spring_law_params();
// integrator, rtol, atol (hop.slip, hop.slipic)
std::vector<Param> integrator_params();
// foot_radius, edge_contact (hop.slip, hop.slipic)
std::vector<Param> edge_rule_params();

// The options after the model's own that hop.slip and hop.slipic share: the spring law, the
// integrator, the edge rule and terrain= (the model's default ground).
std::vector<Param> hybrid_model_params();

// k=, spring=, s_seg=, c_rot=
SpringLaw read_spring_law(Options& options);
// integrator=, rtol=, atol=
StanceSettings read_stance_settings(Options& options);
// foot_radius=, edge_contact=
EdgeContactRule read_edge_rule(Options& options);

// Reads l0=, g= and the hybrid_model_params() into `params` (a SlipParams or SlipicParams), and
// pushes the terrain= option, checked, as the model's default ground.
template <typename Params>
void read_hybrid_model_options(Options& options, Params& params) {
  params.spring = read_spring_law(options);
  params.l0 = options.number("l0");
  params.g = options.number("g");
  params.stance = read_stance_settings(options);
  params.edge = read_edge_rule(options);
  options.push("terrain");
  read_terrain(options.state(), -1);
}

}  // namespace hoplab::lua
