#include "hoplab/leg/presets.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The result of the full fit with the physical bounds of hop.fit_leg (thigh >= 0.3 kg, shank
// >= 0.15 kg, inertias <= 0.8 of their two-end maximum) on the physical ODE leg (contact and
// friction in every phase, motors, a 5 mm reach margin): scripts/fit_leg.lua --set fit=1 --set
// start=paper from the previous preset, to 4 significant digits; the README has its table. The
// segments end on their lightest bounds and the shank's inertia on its largest: the paper's
// read-outs favour light legs. 5.4 kg in all, the backward knee.
LegParams paper_leg() {
  LegParams leg;
  leg.body_mass = 4.95;
  leg.thigh = {0.3, 0.1604, 0.05605, 0.001061};
  leg.shank = {0.15, 0.2406, 0.2134, 0.0006965};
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
