#include "column_docs.hpp"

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
      {"tau_hip, tau_knee", "N m",
       "joint torques the motors gave (a demand beyond one is clipped)"},
      {"knee_deflection", "rad", "phi_knee minus its value at the last touchdown"},
      {"foot_x, foot_y", "m", "the foot point"},
      {"foot_fx, foot_fy", "N", "the ground's force on the foot"},
      {"slipping", "", "1 when the foot slides: the friction force on the cone, mu F_n"},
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

const std::vector<Field>& viability_trace_columns() {
  static const std::vector<Field> columns = {
      {"state", "", "1-based index of the state (both traces)"},
      {"s", "", "with s states: the normalized height m g y / E"},
      {"y, vx, E", "m, m/s, J", "the state's apex and its energy"},
      {"alpha, k | dE", "rad, N/m | J", "pairs: the action"},
      {"y_next, vx_next, s_next", "m, m/s, -", "pairs: the next apex on the nominal ground"},
      {"failure", "",
       "pairs: 0 an apex on the grid, > 0 the model's failure, -1 off the grid, -2 refused, "
       "-3 the cell raised (names in the result's failures)"},
      {"next_state", "", "pairs: the state of the nearest cell the next apex lands in"},
      {"viable, next_measure", "", "pairs: lands in the kernel (1 or 0); the measure reached"},
      {"robust_lower, robust_upper, robust_margin", "m",
       "with terrain_disturbance: the disturbances tolerated at the next stance (pairs: the "
       "widest interval and the largest symmetric range; states: their best action's)"},
      {"in_kernel, viable_actions", "", "states: in the kernel (1 or 0); viable actions"},
      {"measure, weighted_measure", "",
       "states: fraction of viable actions; mean next_measure of the actions"},
      {"target, capture_steps", "",
       "states, with target: the target's cells (1 or 0); fewest steps to them (NaN: more than "
       "capture_steps)"},
  };
  return columns;
}

}  // namespace hoplab::lua
