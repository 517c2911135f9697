#pragma once
// The basin search of basin() in its pieces (private to src/analysis), so that a sweep can
// share one cell's search among workers (analysis/sweep.cpp): the attractors, the fate of each
// scanned height, the edges left to bisect, and the intervals they give.
#include <optional>
#include <vector>

#include "hoplab/analysis/return_map.hpp"

namespace hoplab::basin_search {

// The scanned apex heights: n >= 2 evenly spaced in [y_min, y_max].
struct HeightScan {
  double y_min = 0.0, y_max = 0.0;
  int n = 2;
  double spacing() const { return (y_max - y_min) / (n - 1); }
  double height(int i) const { return y_min + spacing() * i; }
};

// The stable fixed points and the capture radius of each: an iterate has returned to one once
// it is within its radius (well inside the gap to any other fixed point) and the next iterate
// is no farther away.
struct Attractors {
  std::vector<FixedPoint> stable;
  std::vector<double> capture;   // m
  std::vector<double> unstable;  // m, the heights of the unstable fixed points
};
Attractors attractors(const std::vector<FixedPoint>& all, double touchdown_length);

// The stable fixed point (an index into a.stable) whose capture the iterates of an apex at
// height y reach within max_iterations steps, or -1 (a failed step, or none reached).
int destination(const StepModel& model, StepData& data, const StepCommand& command, double E,
                const Terrain& terrain, const Attractors& a, double y, int max_iterations);

// A basin edge to bisect: between a height that returns to stable fixed point `fixed_point`
// and one that does not.
struct EdgeBracket {
  int fixed_point = 0;
  double inside = 0.0, outside = 0.0;
};
// Each stable fixed point's lower and upper brackets, from the destination of every scanned
// height (labels[i] for scan.height(i)); none where the basin reaches the end of the scan.
struct BasinBrackets {
  std::optional<EdgeBracket> lower, upper;
};
std::vector<BasinBrackets> brackets(const Attractors& a, const HeightScan& scan,
                                    const std::vector<int>& labels);

// Bisects the bracket until it is at most `tolerance` wide; the last height found inside. When
// the bracket holds exactly one unstable fixed point u and the heights tolerance / 2 inside and
// outside u go to the attractor and elsewhere, u - tolerance / 2 (inside) is the edge, found
// in two runs of the map.
double bisect_edge(const StepModel& model, StepData& data, const StepCommand& command, double E,
                   const Terrain& terrain, const Attractors& a, const EdgeBracket& bracket,
                   int max_iterations, double tolerance);

// The brackets left to bisect, in order: each stable fixed point's lower, then upper one.
std::vector<EdgeBracket> edge_list(const std::vector<BasinBrackets>& brackets);

// The basin of each stable fixed point, between its bisected edges (`edges`, one per bracket of
// edge_list, in its order; the ends of the scan where a basin has no bracket); each measure adds
// the scanned heights that return to it from outside its interval.
std::vector<BasinInterval> intervals(const Attractors& a, const HeightScan& scan,
                                     const std::vector<int>& labels,
                                     const std::vector<BasinBrackets>& brackets,
                                     const std::vector<double>& edges);

}  // namespace hoplab::basin_search
