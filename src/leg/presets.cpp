#include "hoplab/leg/presets.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The result of the full fit (scripts/fit_leg.lua --set fit=1; its table is in the README),
// to 4 significant digits: 5.4 kg in all, a nearly massless shank, the backward knee. The fit
// ends on the bound of the Fig. 4 energy step (11.5 J), so the shank is 0.2 mm longer than the
// fit's 0.2282 m (CoM fraction kept, inertia at its cap m c (L - c)): rounded, the step fits.
LegParams paper_leg() {
  LegParams leg;
  leg.body_mass = 4.246;
  leg.thigh = {1.104, 0.1685, 0.04988, 0.003114};
  leg.shank = {0.05, 0.2284, 0.2095, 0.0001979};
  leg.knee = Knee::backward;
  return leg;
}

}  // namespace

const std::vector<std::string>& leg_preset_names() {
  static const std::vector<std::string> names = {"paper", "fig2", "default"};
  return names;
}

LegParams leg_preset(const std::string& name) {
  if (name == "paper") return paper_leg();
  if (name == "fig2" || name == "default") return LegParams{};
  std::string names;
  for (const std::string& known : leg_preset_names())
    names += (names.empty() ? "\"" : ", \"") + known + "\"";
  throw InputError("preset", "one of " + names, "\"" + name + "\"");
}

}  // namespace hoplab
