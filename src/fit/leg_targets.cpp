// The paper's read-outs with their tolerances (leg_targets.hpp). The values are those of the
// paper's text and figures (read off the plots to about 2 % of a value and 0.01 m of a
// position); angles from the vertical.
#include "hoplab/fit/leg_targets.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

constexpr double kDeg = M_PI / 180;

std::vector<LegTarget> make_targets() {
  using S = TargetSense;
  return {
      {"fig2_alpha", "Fig. 2", "SLIPic periodic alpha from the apex 0.5 m at 2.5 m/s", "rad",
       17.8 * kDeg, 0.5 * kDeg, S::equal},
      {"fig2_l0_plus", "Fig. 2", "stance rest length l0+ (l_stance) of that hop", "m", 0.336, 0.003,
       S::equal},
      {"fig2_cog_min", "Fig. 2", "lowest CoG height of that hop", "m", 0.24, 0.01, S::equal},
      {"fig2_vy_before", "Fig. 2", "CoG vertical speed just before the impact", "m/s", -2.05, 0.05,
       S::equal},
      {"fig2_vy_after", "Fig. 2", "CoG vertical speed just after the impact", "m/s", -1.9, 0.05,
       S::equal},
      {"fig2_vx_min", "Fig. 2", "lowest forward speed of that hop", "m/s", 2.09, 0.04, S::equal},
      {"fig2_touchdown_x", "Fig. 2", "CoG x at touchdown", "m", 0.53, 0.01, S::equal},
      {"fig2_apex_x", "Fig. 2", "x of the next apex", "m", 1.22, 0.01, S::equal},
      {"touchdown_inner_knee", "Sec. II.G", "inner knee angle at the Fig. 2 touchdown", "rad",
       120 * kDeg, 5 * kDeg, S::equal},
      {"touchdown_loss", "Sec. II.G",
       "impact loss at the Fig. 2 touchdown, fraction of the CoG's kinetic energy", "", 0.12, 0.04,
       S::equal},
      {"fig3c_speed_25", "Fig. 3c", "largest stable apex speed at 25 J, backward knee", "m/s", 1.8,
       0.036, S::equal},
      {"fig3c_speed_35", "Fig. 3c", "largest stable apex speed at 35 J, backward knee", "m/s", 2.62,
       0.052, S::equal},
      {"fig3c_speed_50", "Fig. 3c", "largest stable apex speed at 50 J, backward knee", "m/s", 3.52,
       0.07, S::equal},
      // The paper's leg makes this step (Fig. 4 runs it), so the bound is nearly hard: 0.02 J.
      {"fig4_energy_step", "Fig. 4",
       "largest energy step the 4th stance of Fig. 4 can store (the paper's is 11.5 J)", "J", 11.5,
       0.02, S::at_least},
      {"fig5_peak_torque", "Fig. 5a", "peak knee torque of the ODE leg at 50 J", "N m", 72, 3,
       S::equal},
      {"fig5_flexion", "Fig. 5a", "largest knee flexion from touchdown at 50 J", "rad", 0.6, 0.05,
       S::equal},
      {"fig5_extension", "Fig. 5a", "largest knee extension past touchdown at 50 J", "rad", 0.45,
       0.05, S::equal},
      {"fig5_hysteresis", "Fig. 5a", "knee torque hysteresis at 50 J, of the stored work", "", 0.01,
       0.005, S::at_most},
      {"fig5b_stiffness", "Fig. 5b",
       "knee stiffness under the rectified spring, mean over 25, 30, 40 J", "N m/rad", 45, 5,
       S::equal},
  };
}

}  // namespace

const char* target_sense_name(TargetSense sense) {
  switch (sense) {
    case TargetSense::at_least:
      return ">=";
    case TargetSense::at_most:
      return "<=";
    default:
      return "=";
  }
}

const std::vector<LegTarget>& paper_targets() {
  static const std::vector<LegTarget> targets = make_targets();
  return targets;
}

const LegTarget& paper_target(const std::string& name) {
  std::string names;
  for (const LegTarget& t : paper_targets()) {
    if (t.name == name) return t;
    names += (names.empty() ? "" : ", ") + t.name;
  }
  throw InputError("targets", "names of hoplab's targets (" + names + ")", "\"" + name + "\"");
}

double target_residual(const LegTarget& target, double value) {
  if (std::isnan(value)) return NAN;
  const double d = (value - target.paper) / target.tolerance;
  switch (target.sense) {
    case TargetSense::at_least:
      return std::min(0.0, d);
    case TargetSense::at_most:
      return std::max(0.0, d);
    default:
      return d;
  }
}

bool target_met(double residual) {
  return std::abs(residual) <= 1;
}

}  // namespace hoplab
