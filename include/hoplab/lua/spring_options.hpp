#pragma once
// The spring-law and integrator options that the models share:
// spring="linear"|"rectified", c_rot=, s_seg=, integrator="odeint"|"cvode", rtol=, atol=.
#include <vector>

#include "hoplab/lua/args.hpp"
#include "hoplab/slip/slip_params.hpp"

namespace hoplab::lua {

// spring, s_seg, c_rot (hop.slip, hop.slipic, hop.legsim)
std::vector<Param> spring_law_params();
// integrator, rtol, atol (hop.slip, hop.slipic)
std::vector<Param> integrator_params();

template <typename Params>
void read_spring_law(Options& options, Params& params) {
  params.spring = options.choice("spring") == "linear" ? SpringKind::linear : SpringKind::rectified;
  params.s_seg = options.number("s_seg");
  params.c_rot = options.optional_number("c_rot");
}

template <typename Params>
void read_spring_options(Options& options, Params& params) {
  read_spring_law(options, params);
  params.integrator = options.choice("integrator") == "odeint" ? StanceIntegratorKind::odeint
                                                               : StanceIntegratorKind::cvode;
  params.rtol = options.optional_number("rtol");
  params.atol = options.optional_number("atol");
}

}  // namespace hoplab::lua
