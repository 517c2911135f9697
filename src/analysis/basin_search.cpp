#include "basin_search.hpp"

#include <algorithm>
#include <cmath>

#include "analysis_detail.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab::basin_search {

Attractors attractors(const std::vector<FixedPoint>& all, double touchdown_length) {
  Attractors a;
  for (const FixedPoint& p : all) {
    if (!p.stable) {
      a.unstable.push_back(p.y);
      continue;
    }
    double capture = 1e-3 * touchdown_length;
    for (const FixedPoint& other : all)
      if (other.y != p.y) capture = std::min(capture, 0.25 * std::abs(other.y - p.y));
    a.stable.push_back(p);
    a.capture.push_back(capture);
  }
  return a;
}

int destination(const StepModel& model, StepData& data, const StepCommand& command, double E,
                const Terrain& terrain, const Attractors& a, double y, int max_iterations) {
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    ApexMapResult next = analysis_detail::try_apex_map(model, data, y, E, command, terrain);
    if (!next.ok) return -1;
    for (std::size_t j = 0; j < a.stable.size(); ++j) {
      double d = std::abs(y - a.stable[j].y);
      if (d < a.capture[j] && std::abs(next.y - a.stable[j].y) <= std::max(d, 1e-9))
        return static_cast<int>(j);
    }
    y = next.y;
  }
  return -1;
}

std::vector<BasinBrackets> brackets(const Attractors& a, const HeightScan& scan,
                                    const std::vector<int>& labels) {
  const int n = scan.n;
  std::vector<BasinBrackets> out;
  for (std::size_t j = 0; j < a.stable.size(); ++j) {
    const int jj = static_cast<int>(j);
    const double y = a.stable[j].y;
    // The scan interval [below, below + 1] holds the fixed point; the basin's run of heights
    // labelled j extends from it to lo + 1 .. hi - 1.
    int below = static_cast<int>(std::floor((y - scan.y_min) / scan.spacing()));
    below = std::clamp(below, 0, n - 2);
    int lo = below, hi = below + 1;
    while (lo >= 0 && labels[lo] == jj) --lo;
    while (hi < n && labels[hi] == jj) ++hi;
    BasinBrackets b;
    if (lo >= 0) b.lower = EdgeBracket{jj, lo == below ? y : scan.height(lo + 1), scan.height(lo)};
    if (hi < n)
      b.upper = EdgeBracket{jj, hi == below + 1 ? y : scan.height(hi - 1), scan.height(hi)};
    out.push_back(b);
  }
  return out;
}

namespace {

// The one unstable fixed point strictly inside (lo, hi) by more than `margin`, if exactly one.
std::optional<double> unstable_between(const Attractors& a, double lo, double hi, double margin) {
  std::optional<double> found;
  for (double u : a.unstable) {
    if (u <= lo + margin || u >= hi - margin) continue;
    if (found) return std::nullopt;
    found = u;
  }
  return found;
}

}  // namespace

double bisect_edge(const StepModel& model, StepData& data, const StepCommand& command, double E,
                   const Terrain& terrain, const Attractors& a, const EdgeBracket& bracket,
                   int max_iterations, double tolerance) {
  double inside = bracket.inside, outside = bracket.outside;
  auto to = [&](double y) {
    return destination(model, data, command, E, terrain, a, y, max_iterations);
  };
  // A basin edge on an unstable fixed point u (the usual upper edge): iterates near u leave it
  // slowly, so each bisection step there costs many steps of the map, and to 1e-9 m there are
  // about 30 of them. When u is the only unstable fixed point in the bracket and the heights
  // tolerance / 2 either side of it go to the attractor and elsewhere, the edge is found there.
  const double half = 0.5 * tolerance;
  const std::optional<double> u =
      unstable_between(a, std::min(inside, outside), std::max(inside, outside), half);
  if (u) {
    const double step = outside > inside ? half : -half;
    poll_interrupt();
    if (to(*u - step) == bracket.fixed_point && to(*u + step) != bracket.fixed_point)
      return *u - step;
  }
  while (std::abs(outside - inside) > tolerance) {
    poll_interrupt();
    double mid = 0.5 * (inside + outside);
    (to(mid) == bracket.fixed_point ? inside : outside) = mid;
  }
  return inside;
}

std::vector<EdgeBracket> edge_list(const std::vector<BasinBrackets>& brackets) {
  std::vector<EdgeBracket> edges;
  for (const BasinBrackets& b : brackets) {
    if (b.lower) edges.push_back(*b.lower);
    if (b.upper) edges.push_back(*b.upper);
  }
  return edges;
}

std::vector<BasinInterval> intervals(const Attractors& a, const HeightScan& scan,
                                     const std::vector<int>& labels,
                                     const std::vector<BasinBrackets>& brackets,
                                     const std::vector<double>& edges) {
  std::vector<BasinInterval> out;
  std::size_t next = 0;
  for (std::size_t j = 0; j < brackets.size(); ++j) {
    BasinInterval b;
    b.fixed_point = a.stable[j];
    b.lower = brackets[j].lower ? edges.at(next++) : scan.y_min;
    b.upper = brackets[j].upper ? edges.at(next++) : scan.y_max;
    b.measure = b.upper - b.lower;
    for (int i = 0; i < scan.n; ++i) {
      const double y = scan.height(i);
      if (labels[i] == static_cast<int>(j) && (y < b.lower || y > b.upper))
        b.measure += scan.spacing();
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace hoplab::basin_search
