#pragma once
// What each column of the traces hoplab makes holds, with its unit, for help() (the README's
// CSV tables say the same).
#include <vector>

#include "hoplab/lua/spec.hpp"

namespace hoplab::lua {

// m:trajectory of SLIP and SLIPic: t, x, y, vx, vy, phase, foot_x, foot_y, l, F_leg, E_*.
const std::vector<Field>& hybrid_trace_columns();
// sim:run: q and rates, CoG, torques, knee deflection, foot and ground force, energies, the
// SLIPic reference.
const std::vector<Field>& legsim_trace_columns_doc();
// hop.sweep: one row per cell and fixed point.
const std::vector<Field>& sweep_trace_columns();
// hop.viability: its pairs and states traces.
const std::vector<Field>& viability_trace_columns();

}  // namespace hoplab::lua
