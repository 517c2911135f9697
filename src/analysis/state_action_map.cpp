#include "hoplab/analysis/state_action_map.hpp"

#include <cmath>
#include <cstdio>

#include "hoplab/analysis/grid_rule.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/memory.hpp"

namespace hoplab {
namespace {

std::string gib(double bytes) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  return text;
}

std::string count(double n) {
  char text[64];
  std::snprintf(text, sizeof text, "%.0f", n);
  return text;
}

}  // namespace

double viability_bytes(double states, double actions, double disturbances) {
  // Per transition: itself, its landing, and up to four reverse edges of the kernel iteration.
  const double per_transition = sizeof(Transition) + sizeof(Landing) + 4 * sizeof(std::uint32_t);
  return states * actions * disturbances * per_transition;
}

void check_viability_size(double states, double actions, double disturbances) {
  const double bytes = viability_bytes(states, actions, disturbances);
  // Pair indices are 32-bit in the kernel iteration.
  if (bytes > kMaxViabilityBytes || states * actions >= 4e9)
    throw InputError("states x actions x terrain_disturbance",
                     "at most " + gib(kMaxViabilityBytes) + " of map",
                     count(states) + " x " + count(actions) + " x " + count(disturbances) + " = " +
                         count(states * actions * disturbances) + " transitions, " + gib(bytes));
  // The map and the study's rows (six numbers a transition) are asked for before any cell is
  // computed: under a memory limit the map would fail only after all of them (issue 27).
  require_memory(bytes + states * actions * disturbances * 6 * sizeof(double),
                 "the map of " + count(states * actions * disturbances) + " transitions with its rows");
}

StateActionMap::StateActionMap(StateGrid states, ActionGrid actions,
                               std::vector<double> disturbances, double mass, double gravity)
    : states_(std::move(states)),
      actions_(std::move(actions)),
      disturbances_(std::move(disturbances)),
      n_states_(states_.size()),
      n_actions_(actions_.size()),
      mass_(mass),
      gravity_(gravity) {
  check_disturbances(disturbances_);
  for (std::size_t i = 0; i < disturbances_.size(); ++i)
    if (std::abs(disturbances_[i]) <= 1e-12) {
      nominal_ = i;
      disturbances_[i] = 0.0;
    }
  check_viability_size(double(n_states_), double(n_actions_), double(disturbances_.size()));
  Transition empty;
  empty.next = {NAN, NAN, NAN};
  transitions_.assign(n_states_ * n_actions_ * disturbances_.size(), empty);
}

}  // namespace hoplab
