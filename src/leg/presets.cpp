#include "hoplab/leg/presets.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The result of the full fit (scripts/fit_leg.lua --set fit=1; its table is in the README),
// to 4 significant digits: 5.4 kg in all, a nearly massless shank, the backward knee.
LegParams paper_leg() {
  LegParams leg;
  leg.body_mass = 4.295;
  leg.thigh = {1.055, 0.1693, 0.05097, 0.003041};
  leg.shank = {0.05, 0.2275, 0.1477, 0.0005893};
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
  throw InputError("preset", "one of \"paper\", \"fig2\", \"default\"", "\"" + name + "\"");
}

}  // namespace hoplab
