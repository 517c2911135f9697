#include "hoplab/model/foothold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoplab {

namespace {

// The gap whose end is the first at or after x (gaps are sorted and disjoint): the one that
// holds x or the next one; the one before it is the nearest on the left.
std::vector<GapInterval>::const_iterator gap_from(const std::vector<GapInterval>& gaps, double x) {
  return std::lower_bound(gaps.begin(), gaps.end(), x,
                          [](const GapInterval& g, double value) { return g.end < value; });
}

// The distance from x to the nearest edge of a gap, 0 inside one; +infinity without gaps.
double gap_distance(const Terrain& terrain, double x) {
  double nearest = std::numeric_limits<double>::infinity();
  const std::vector<GapInterval>* gaps = terrain.gaps();
  if (!gaps) return nearest;
  const auto next = gap_from(*gaps, x);
  if (next != gaps->end()) {
    if (next->begin <= x) return 0.0;
    nearest = next->begin - x;
  }
  if (next != gaps->begin()) nearest = std::min(nearest, x - (next - 1)->end);
  return nearest;
}

}  // namespace

double riser_distance(const Terrain& terrain, double x, double limit) {
  const double none = std::numeric_limits<double>::infinity();
  if (!(limit > 0)) return none;
  const double gap = gap_distance(terrain, x);
  const std::vector<TerrainVertex>* profile = terrain.profile();
  if (!profile) return gap < limit ? gap : none;
  const std::vector<TerrainVertex>& v = *profile;
  auto by_x = [](const TerrainVertex& a, double value) { return a.x < value; };
  // The vertices with x in [x - limit, x + limit]; a riser is a pair of them at one x.
  auto first = std::lower_bound(v.begin(), v.end(), x - limit, by_x);
  double nearest = gap;
  for (auto it = first; it != v.end() && it->x <= x + limit; ++it)
    if (it + 1 != v.end() && (it + 1)->x == it->x && (it + 1)->h != it->h)
      nearest = std::min(nearest, std::abs(it->x - x));
  return nearest < limit ? nearest : none;
}

bool swing_meets_step(const Terrain& terrain, double x, double clearance) {
  constexpr double kReach = 1.0;  // m, the risers looked at ahead (higher steps are no hop's)
  constexpr double kRise = 1e-3;  // m, a riser's top this little above the ground is no step up
  const std::vector<TerrainVertex>* profile = terrain.profile();
  if (!profile || !(clearance > 0)) return false;
  const std::vector<TerrainVertex>& v = *profile;
  const double ground = terrain.height(x);
  auto after = std::upper_bound(v.begin(), v.end(), x,
                                [](double value, const TerrainVertex& a) { return value < a.x; });
  for (auto it = after; it != v.end() && it + 1 != v.end() && it->x <= x + kReach; ++it)
    if ((it + 1)->x == it->x) {
      const double rise = std::max(it->h, (it + 1)->h) - ground;
      if (rise > kRise && rise > (it->x - x) - clearance) return true;
    }
  return false;
}

double edge_clearance(const Terrain& terrain, const BallisticPath& path, double t_end) {
  double nearest = std::numeric_limits<double>::infinity();
  if (path.vx == 0) return nearest;
  const double x_lo = std::min(path.x(0), path.x(t_end)), x_hi = std::max(path.x(0), path.x(t_end));
  // The distance from the path of a corner at (x, h), the path taken as straight near it.
  auto pass = [&](double x, double h) {
    const double t = (x - path.x0) / path.vx, vy = path.vy - path.g * t;
    nearest = std::min(nearest, (path.y(t) - h) * std::abs(path.vx) / std::hypot(path.vx, vy));
  };
  // A gap's edges are corners too (a terrain without a profile has no risers to show them).
  if (const std::vector<GapInterval>* gaps = terrain.gaps())
    for (auto g = gap_from(*gaps, x_lo); g != gaps->end() && g->begin <= x_hi; ++g) {
      if (g->begin >= x_lo) pass(g->begin, terrain.height(std::nextafter(g->begin, -INFINITY)));
      if (g->end <= x_hi) pass(g->end, terrain.height(g->end));
    }
  const std::vector<TerrainVertex>* profile = terrain.profile();
  if (!profile) return nearest;
  const std::vector<TerrainVertex>& v = *profile;
  auto by_x = [](const TerrainVertex& a, double value) { return a.x < value; };
  for (auto it = std::lower_bound(v.begin(), v.end(), x_lo, by_x);
       it != v.end() && it + 1 != v.end() && it->x <= x_hi; ++it) {
    if ((it + 1)->x != it->x || (it + 1)->h == it->h) continue;
    pass(it->x, std::max(it->h, (it + 1)->h));
  }
  return nearest;
}

BallisticPath foot_descent(const Apex& apex, const EventState& touchdown, double g) {
  return {apex.x + (touchdown.foot_x - touchdown.x), apex.y - (touchdown.y - touchdown.foot_y),
          apex.vx, 0.0, g};
}

bool foothold_clear(const Terrain& terrain, const Apex& apex, const EventState& touchdown, double g,
                    double margin, double path_margin) {
  return !std::isfinite(riser_distance(terrain, touchdown.foot_x, margin)) &&
         !(edge_clearance(terrain, foot_descent(apex, touchdown, g), touchdown.t) < path_margin);
}

}  // namespace hoplab
