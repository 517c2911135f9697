#pragma once
// State-action maps built by hand for the viability tests: states on a height grid (the next
// apex's y is where a transition goes), actions numbered by their alpha, and disturbances.
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "hoplab/analysis/state_action_map.hpp"

namespace hoplab::test {

// Where a transition goes: a height, or nothing (a fall).
using Rule = std::function<std::optional<double>(double y, std::size_t action, double d)>;

// States y = values, `actions` actions (alpha = 0.1, 0.2, ...), disturbances `ds`; each
// transition from `rule`.
inline StateActionMap hand_map(const std::vector<double>& values, std::size_t actions,
                               const Rule& rule, const std::vector<double>& ds = {0.0}) {
  StateGrid states;
  states.kind = StateKind::height;
  states.first = values;
  states.E = 1e9;
  ActionGrid grid;
  for (std::size_t a = 0; a < actions; ++a) grid.alpha.push_back(0.1 * double(a + 1));
  StateActionMap map(states, grid, ds, 1.0, 9.81);
  for (std::size_t s = 0; s < values.size(); ++s)
    for (std::size_t a = 0; a < actions; ++a)
      for (std::size_t d = 0; d < ds.size(); ++d) {
        Transition& t = map.at(s, a, d);
        if (std::optional<double> next = rule(values[s], a, ds[d])) {
          t.next = {0.0, *next, 1.0};
        } else {
          t.failure = Failure::fall;
        }
      }
  return map;
}

// 1, 2, ..., n
inline std::vector<double> heights(int n) {
  std::vector<double> v;
  for (int i = 1; i <= n; ++i) v.push_back(i);
  return v;
}

}  // namespace hoplab::test
