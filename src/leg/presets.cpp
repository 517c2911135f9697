#include "hoplab/leg/presets.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The result of the full fit (scripts/fit_leg.lua; its table is in the README): 5.4 kg in
// all, light segments, the backward knee.
LegParams paper_leg() {
  LegParams leg;
  leg.body_mass = 4.8;
  leg.thigh = {0.4, 0.2, 0.06, 0.0015};
  leg.shank = {0.2, 0.2, 0.05, 0.0005};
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
