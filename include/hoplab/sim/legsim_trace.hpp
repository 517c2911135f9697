#pragma once
// The columns of a simulated leg's trace (README "CSV columns"), as one {column, name, unit}
// table, and a row filled column by column:
//   t, hop, phase (0 flight, 1 stance); x_body, y_body, phi_hip, phi_knee, phi_hip_rate,
//   phi_knee_rate (q and its rates); cog_x, cog_y, cog_vx, cog_vy; tau_hip, tau_knee (as the motors
//   gave them); knee_deflection (phi_knee minus its value at the last touchdown; in flight minus
//   the commanded touchdown posture); foot_x, foot_y; foot_fx, foot_fy (the ground's force on the
//   foot over the step before the row); slipping (1 when the foot slides, |F_t| = mu F_n); E_kin
//   (all bodies), E_kin_cog (m |v_CoG|^2 / 2), E_pot (m g y_CoG), E_spring (the virtual spring),
//   E_total = E_kin_cog + E_pot + E_spring (SLIPic's energy); cog_ref_x, cog_ref_y (the SLIPic CoG
//   of the same hop from its start apex).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace hoplab {

enum class LegSimColumn : std::size_t {
  t,
  hop,
  phase,
  x_body,
  y_body,
  phi_hip,
  phi_knee,
  phi_hip_rate,
  phi_knee_rate,
  cog_x,
  cog_y,
  cog_vx,
  cog_vy,
  tau_hip,
  tau_knee,
  knee_deflection,
  foot_x,
  foot_y,
  foot_fx,
  foot_fy,
  slipping,
  E_kin,
  E_kin_cog,
  E_pot,
  E_spring,
  E_total,
  cog_ref_x,
  cog_ref_y,
  count
};
inline constexpr std::size_t kLegSimColumns = static_cast<std::size_t>(LegSimColumn::count);

struct LegSimColumnSpec {
  LegSimColumn column;
  const char* name;
  const char* unit;
};

// The layout, in column order.
namespace legsim_trace_detail {
using C = LegSimColumn;
inline constexpr std::array<LegSimColumnSpec, kLegSimColumns> kLegSimLayout = {{
    {C::t, "t", "s"},
    {C::hop, "hop", ""},
    {C::phase, "phase", ""},
    {C::x_body, "x_body", "m"},
    {C::y_body, "y_body", "m"},
    {C::phi_hip, "phi_hip", "rad"},
    {C::phi_knee, "phi_knee", "rad"},
    {C::phi_hip_rate, "phi_hip_rate", "rad/s"},
    {C::phi_knee_rate, "phi_knee_rate", "rad/s"},
    {C::cog_x, "cog_x", "m"},
    {C::cog_y, "cog_y", "m"},
    {C::cog_vx, "cog_vx", "m/s"},
    {C::cog_vy, "cog_vy", "m/s"},
    {C::tau_hip, "tau_hip", "N m"},
    {C::tau_knee, "tau_knee", "N m"},
    {C::knee_deflection, "knee_deflection", "rad"},
    {C::foot_x, "foot_x", "m"},
    {C::foot_y, "foot_y", "m"},
    {C::foot_fx, "foot_fx", "N"},
    {C::foot_fy, "foot_fy", "N"},
    {C::slipping, "slipping", ""},
    {C::E_kin, "E_kin", "J"},
    {C::E_kin_cog, "E_kin_cog", "J"},
    {C::E_pot, "E_pot", "J"},
    {C::E_spring, "E_spring", "J"},
    {C::E_total, "E_total", "J"},
    {C::cog_ref_x, "cog_ref_x", "m"},
    {C::cog_ref_y, "cog_ref_y", "m"},
}};
constexpr bool in_column_order(const std::array<LegSimColumnSpec, kLegSimColumns>& layout) {
  for (std::size_t i = 0; i < layout.size(); ++i)
    if (static_cast<std::size_t>(layout[i].column) != i) return false;
  return true;
}
}  // namespace legsim_trace_detail

using legsim_trace_detail::kLegSimLayout;
static_assert(legsim_trace_detail::in_column_order(kLegSimLayout),
              "kLegSimLayout out of column order");

std::vector<std::string> legsim_trace_columns();
std::vector<std::string> legsim_trace_units();  // SI unit of each column

class LegSimRow {
 public:
  double& operator[](LegSimColumn c) { return values_[static_cast<std::size_t>(c)]; }
  const double* data() const { return values_.data(); }
  static constexpr std::size_t size() { return kLegSimColumns; }

 private:
  std::array<double, kLegSimColumns> values_{};
};

}  // namespace hoplab
