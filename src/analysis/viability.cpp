#include "hoplab/analysis/viability.hpp"

#include <algorithm>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

std::vector<char> target_cells(const StateActionMap& map, const std::array<double, 2>& target,
                               GridRule rule) {
  const Landing landing = landing_of(map.states(), target, rule);
  if (landing.count == 0)
    throw InputError("target", "an apex on the state grid",
                     "{" + format_number(target[0]) +
                         (map.states().axes() == 2 ? ", " + format_number(target[1]) : "") +
                         "}, which lands on no cell");
  std::vector<char> cells(map.state_count(), 0);
  for (std::uint8_t i = 0; i < landing.count; ++i) cells[landing.cells[i]] = 1;
  return cells;
}

}  // namespace

ViabilityResult analyze_viability(const StateActionMap& map, const ViabilitySettings& settings) {
  ViabilityResult r;
  r.rule = settings.rule;
  r.landings = landing_table(map, settings.rule);
  const std::vector<std::size_t> nominal = {map.nominal()};
  r.kernel = viability_kernel(r.landings, nominal);
  r.viable = pairs_into(r.landings, r.kernel.inside, nominal);
  r.viable_pairs = static_cast<std::size_t>(std::count(r.viable.begin(), r.viable.end(), 1));
  r.measure = viability_measure(r.landings, r.viable, map.nominal());
  r.robustness = terrain_robustness(r.landings, map.disturbances(), map.nominal(), r.kernel);
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a)
      for (std::size_t d = 0; d < map.disturbance_count(); ++d)
        r.refused += map.at(s, a, d).refused;
  if (settings.target) {
    if (settings.capture_steps < 1 || settings.capture_steps > 1000)
      throw InputError("capture_steps", "a whole number in [1, 1000]",
                       std::to_string(settings.capture_steps));
    r.target = target_cells(map, *settings.target, settings.rule);
    r.capture = capture_steps(r.landings, map.nominal(), r.target, settings.capture_steps);
  }
  return r;
}

}  // namespace hoplab
