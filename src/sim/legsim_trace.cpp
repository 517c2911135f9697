#include "hoplab/sim/legsim_trace.hpp"

namespace hoplab {

std::vector<std::string> legsim_trace_columns() {
  std::vector<std::string> names;
  for (const LegSimColumnSpec& c : kLegSimLayout) names.emplace_back(c.name);
  return names;
}

std::vector<std::string> legsim_trace_units() {
  std::vector<std::string> units;
  for (const LegSimColumnSpec& c : kLegSimLayout) units.emplace_back(c.unit);
  return units;
}

}  // namespace hoplab
