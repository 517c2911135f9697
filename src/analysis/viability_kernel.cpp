#include "hoplab/analysis/viability_kernel.hpp"

#include <algorithm>
#include <cstdint>

#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {

// For each state, the pairs that land on it (for some listed disturbance), as CSR arrays: the
// pairs of state c are pairs[begin[c] .. begin[c + 1]).
struct ReverseEdges {
  std::vector<std::size_t> begin;
  std::vector<std::uint32_t> pairs;
};

ReverseEdges reverse_edges(const LandingTable& table, const std::vector<char>& alive,
                           const std::vector<std::size_t>& disturbances) {
  ReverseEdges edges;
  edges.begin.assign(table.states + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    for (std::size_t p = 0; p < alive.size(); ++p) {
      if (!alive[p]) continue;
      for (std::size_t d : disturbances) {
        const Landing& l = table.landings[p * table.disturbances + d];
        for (std::uint8_t i = 0; i < l.count; ++i) visit(l.cells[i], p);
      }
    }
  };
  for_each_edge([&](std::uint32_t cell, std::size_t) { ++edges.begin[cell + 1]; });
  for (std::size_t c = 0; c < table.states; ++c) edges.begin[c + 1] += edges.begin[c];
  edges.pairs.resize(edges.begin.back());
  std::vector<std::size_t> next(edges.begin.begin(), edges.begin.end() - 1);
  for_each_edge([&](std::uint32_t cell, std::size_t p) {
    edges.pairs[next[cell]++] = static_cast<std::uint32_t>(p);
  });
  return edges;
}

}  // namespace

std::vector<char> pairs_into(const LandingTable& table, const std::vector<char>& set,
                             const std::vector<std::size_t>& disturbances) {
  std::vector<char> into(table.states * table.actions, 0);
  for (std::size_t p = 0; p < into.size(); ++p) {
    bool all = true;
    for (std::size_t d : disturbances)
      all = all && lands_in(table.landings[p * table.disturbances + d], set);
    into[p] = all;
  }
  return into;
}

Kernel viability_kernel(const LandingTable& table, const std::vector<std::size_t>& disturbances) {
  poll_interrupt();
  // A pair is alive while all its landings lie in the current set; at first, in every state.
  std::vector<char> alive = pairs_into(table, std::vector<char>(table.states, 1), disturbances);
  const ReverseEdges edges = reverse_edges(table, alive, disturbances);
  std::vector<std::size_t> alive_actions(table.states, 0);
  for (std::size_t p = 0; p < alive.size(); ++p) alive_actions[p / table.actions] += alive[p];

  Kernel kernel;
  kernel.inside.assign(table.states, 1);
  // States leave in rounds: round 1 those without a live action, round r + 1 those whose last
  // live action landed on a state of round r. First in, first out keeps the rounds in order.
  std::vector<std::uint32_t> queue;
  std::vector<int> round(table.states, 0);
  for (std::size_t s = 0; s < table.states; ++s)
    if (alive_actions[s] == 0) {
      kernel.inside[s] = 0;
      round[s] = 1;
      queue.push_back(static_cast<std::uint32_t>(s));
    }
  int last_round = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t gone = queue[head];
    last_round = std::max(last_round, round[gone]);
    for (std::size_t e = edges.begin[gone]; e < edges.begin[gone + 1]; ++e) {
      const std::uint32_t p = edges.pairs[e];
      if (!alive[p]) continue;
      alive[p] = 0;
      const std::size_t s = p / table.actions;
      if (--alive_actions[s] == 0 && kernel.inside[s]) {
        kernel.inside[s] = 0;
        round[s] = round[gone] + 1;
        queue.push_back(static_cast<std::uint32_t>(s));
      }
    }
  }
  kernel.size = table.states - queue.size();
  kernel.iterations = last_round + 1;
  return kernel;
}

}  // namespace hoplab
