#include "hoplab/analysis/viability_measure.hpp"

#include <cstdint>

namespace hoplab {

ViabilityMeasure viability_measure(const LandingTable& table, const std::vector<char>& viable,
                                   std::size_t disturbance) {
  ViabilityMeasure m;
  const double actions = static_cast<double>(table.actions);
  m.measure.assign(table.states, 0.0);
  for (std::size_t p = 0; p < viable.size(); ++p) m.measure[p / table.actions] += viable[p];
  for (double& value : m.measure) value /= actions;
  m.next_measure.assign(viable.size(), 0.0);
  m.weighted_measure.assign(table.states, 0.0);
  for (std::size_t p = 0; p < viable.size(); ++p) {
    if (!viable[p]) continue;
    const Landing& l = table.landings[p * table.disturbances + disturbance];
    double sum = 0;
    for (std::uint8_t i = 0; i < l.count; ++i) sum += m.measure[l.cells[i]];
    m.next_measure[p] = sum / l.count;
    m.weighted_measure[p / table.actions] += m.next_measure[p];
  }
  for (double& value : m.weighted_measure) value /= actions;
  return m;
}

}  // namespace hoplab
