#include "hoplab/lua/column_docs.hpp"

namespace hoplab::lua {

const std::vector<Field>& hybrid_trace_columns() {
  static const std::vector<Field> columns = {
      {"t", "s", "time since the start apex"},
      {"x, y", "m", "CoG position"},
      {"vx, vy", "m/s", "CoG velocity"},
      {"phase", "", "0 in flight, 1 in stance"},
      {"foot_x, foot_y", "m", "the foot point (in stance: the contact point)"},
      {"l", "m", "CoG-foot distance"},
      {"F_leg", "N", "spring force along the leg, compressive positive"},
      {"E_kin, E_pot, E_spring", "J", "kinetic, potential (m g y) and spring energy"},
      {"E_total", "J", "their sum (flat in SLIPic across the impact: the pre-compression)"},
  };
  return columns;
}

const std::vector<Field>& legsim_trace_columns_doc() {
  static const std::vector<Field> columns = {
      {"t", "s", "time since the start apex"},
      {"hop, phase", "", "hop number (from 1); 0 in flight, 1 in stance"},
      {"x_body, y_body", "m", "the hip (the main body's CoM)"},
      {"phi_hip, phi_knee", "rad", "thigh angle from the downward vertical; shank against thigh"},
      {"phi_hip_rate, phi_knee_rate", "rad/s", "their rates"},
      {"cog_x, cog_y, cog_vx, cog_vy", "m, m/s", "the aggregated CoG and its velocity"},
      {"tau_hip, tau_knee", "N m", "joint torques"},
      {"knee_deflection", "rad", "phi_knee minus its value at the last touchdown"},
      {"foot_x, foot_y", "m", "the foot point"},
      {"foot_fx, foot_fy", "N", "the ground's force on the foot"},
      {"slipping", "", "1 when the tangential force exceeds mu times the normal force"},
      {"E_kin", "J", "kinetic energy of all bodies"},
      {"E_kin_cog, E_pot, E_spring", "J", "m |v_CoG|^2 / 2, m g y_CoG, the virtual spring"},
      {"E_total", "J", "E_kin_cog + E_pot + E_spring: SLIPic's energy"},
      {"cog_ref_x, cog_ref_y", "m",
       "SLIPic's CoG for the same hop from its apex (NaN outside that hop's recorded span, e.g. "
       "after the last apex)"},
  };
  return columns;
}

const std::vector<Field>& sweep_trace_columns() {
  static const std::vector<Field> columns = {
      {"knee", "", "with knee=: 0 forward, 1 backward"},
      {"alpha", "rad", "angle of attack of the cell"},
      {"k", "N/m", "leg stiffness of the cell"},
      {"E", "J", "energy level of the cell"},
      {"y, vx", "m, m/s", "the fixed point (NaN in a cell without one)"},
      {"slope, stable", "", "its slope dy_{i+1}/dy_i and stability (1 or 0)"},
      {"basin_lower, basin_upper", "m",
       "its basin interval (NaN for unstable points; none with basins = false)"},
      {"basin_measure", "m", "total length of the heights that return"},
      {"n_fixed", "", "fixed points in the cell"},
  };
  return columns;
}

}  // namespace hoplab::lua
