#pragma once
// Named legs. "fig2" (also "default") is LegParams{}: 3.6/1.2/0.6 kg on 0.2 m segments, the
// forward-knee leg chosen for Fig. 2 alone. "paper" is the one leg fitted to all of the paper's
// read-outs at once (scripts/fit_leg.lua, fit/leg_fit.hpp), with the knee the fit chose
// for the figures that do not name one; every figure script uses it.
#include <string>
#include <vector>

#include "hoplab/leg/params.hpp"

namespace hoplab {

// The preset called `name`; InputError naming "preset" (and the known names) otherwise.
LegParams leg_preset(const std::string& name);
// "paper", "fig2", "default"
const std::vector<std::string>& leg_preset_names();

}  // namespace hoplab
