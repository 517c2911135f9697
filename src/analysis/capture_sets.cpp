#include "hoplab/analysis/capture_sets.hpp"

#include "hoplab/core/interrupt.hpp"

namespace hoplab {

std::vector<int> capture_steps(const LandingTable& table, std::size_t disturbance,
                               const std::vector<char>& target, int max_steps) {
  std::vector<int> steps(table.states, -1);
  std::vector<char> captured = target;
  for (std::size_t s = 0; s < table.states; ++s)
    if (target[s]) steps[s] = 0;
  for (int n = 1; n <= max_steps; ++n) {
    poll_interrupt();
    // C_n from C_{n-1}: states newly captured this round join only after it.
    std::vector<char> next = captured;
    bool grew = false;
    for (std::size_t s = 0; s < table.states; ++s) {
      if (captured[s]) continue;
      for (std::size_t a = 0; a < table.actions && !next[s]; ++a) {
        if (lands_in(table.at(s, a, disturbance), captured)) {
          next[s] = 1;
          steps[s] = n;
          grew = true;
        }
      }
    }
    captured.swap(next);
    if (!grew) break;
  }
  return steps;
}

}  // namespace hoplab
