#include "hoplab/analysis/terrain_robustness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hoplab {
namespace {

// The distinct |d| of the grid, ascending (0 first), and for each disturbance the index of its
// range: disturbance i belongs to every range from range_of[i] on.
struct Ranges {
  std::vector<double> values;
  std::vector<std::size_t> range_of;
};

Ranges ranges_of(const std::vector<double>& disturbances) {
  std::vector<double> sizes;
  for (double d : disturbances) sizes.push_back(std::abs(d));
  std::sort(sizes.begin(), sizes.end());
  const double tolerance = 1e-9 * sizes.back();
  Ranges r;
  for (double size : sizes)
    if (r.values.empty() || size > r.values.back() + tolerance)
      r.values.push_back(size);
    else
      r.values.back() = size;  // a group of equal sizes is named by its largest
  for (double d : disturbances) {
    std::size_t j = 0;
    while (std::abs(d) > r.values[j] + tolerance) ++j;
    r.range_of.push_back(j);
  }
  return r;
}

// One pair's range, and the number of grid ranges it tolerates (0: not even the nominal).
DisturbanceRange pair_range(const LandingTable& table, std::size_t pair,
                            const std::vector<double>& disturbances, std::size_t nominal,
                            const Ranges& ranges, const std::vector<char>& kernel,
                            std::size_t& tolerated_ranges) {
  auto tolerated = [&](std::size_t d) {
    return lands_in(table.landings[pair * table.disturbances + d], kernel);
  };
  tolerated_ranges = 0;
  DisturbanceRange range;
  if (!tolerated(nominal)) return range;
  std::size_t lo = nominal, hi = nominal;
  while (lo > 0 && tolerated(lo - 1)) --lo;
  while (hi + 1 < disturbances.size() && tolerated(hi + 1)) ++hi;
  range.lower = disturbances[lo];
  range.upper = disturbances[hi];
  std::size_t first_failing = ranges.values.size();
  for (std::size_t d = 0; d < disturbances.size(); ++d)
    if (!tolerated(d)) first_failing = std::min(first_failing, ranges.range_of[d]);
  tolerated_ranges = first_failing;
  range.margin = ranges.values[first_failing - 1];
  return range;
}

// Better: a larger margin, then a wider interval; the first action wins ties.
bool better(const DisturbanceRange& a, const DisturbanceRange& b) {
  if (std::isnan(a.margin)) return false;
  if (std::isnan(b.margin) || a.margin > b.margin) return true;
  return a.margin == b.margin && a.upper - a.lower > b.upper - b.lower;
}

}  // namespace

TerrainRobustness terrain_robustness(const LandingTable& table,
                                     const std::vector<double>& disturbances, std::size_t nominal,
                                     const Kernel& kernel) {
  const Ranges ranges = ranges_of(disturbances);
  TerrainRobustness out;
  out.pairs.resize(table.states * table.actions);
  out.states.resize(table.states);
  std::vector<std::size_t> pair_ranges(out.pairs.size()), state_ranges(table.states, 0);
  for (std::size_t p = 0; p < out.pairs.size(); ++p) {
    out.pairs[p] =
        pair_range(table, p, disturbances, nominal, ranges, kernel.inside, pair_ranges[p]);
    const std::size_t s = p / table.actions;
    if (better(out.pairs[p], out.states[s])) out.states[s] = out.pairs[p];
    state_ranges[s] = std::max(state_ranges[s], pair_ranges[p]);
  }
  for (std::size_t j = 1; j < ranges.values.size(); ++j) {
    RobustSet set;
    set.range = ranges.values[j];
    set.pairs = static_cast<std::size_t>(std::count_if(pair_ranges.begin(), pair_ranges.end(),
                                                       [&](std::size_t n) { return n > j; }));
    set.states = static_cast<std::size_t>(std::count_if(state_ranges.begin(), state_ranges.end(),
                                                        [&](std::size_t n) { return n > j; }));
    std::vector<std::size_t> within;
    for (std::size_t d = 0; d < disturbances.size(); ++d)
      if (ranges.range_of[d] <= j) within.push_back(d);
    set.kernel = viability_kernel(table, within);
    out.sets.push_back(std::move(set));
  }
  return out;
}

}  // namespace hoplab
