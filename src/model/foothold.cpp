#include "hoplab/model/foothold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoplab {

double riser_distance(const Terrain& terrain, double x, double limit) {
  const double none = std::numeric_limits<double>::infinity();
  const std::vector<TerrainVertex>* profile = terrain.profile();
  if (!profile || !(limit > 0)) return none;
  const std::vector<TerrainVertex>& v = *profile;
  auto by_x = [](const TerrainVertex& a, double value) { return a.x < value; };
  // The vertices with x in [x - limit, x + limit]; a riser is a pair of them at one x.
  auto first = std::lower_bound(v.begin(), v.end(), x - limit, by_x);
  double nearest = none;
  for (auto it = first; it != v.end() && it->x <= x + limit; ++it)
    if (it + 1 != v.end() && (it + 1)->x == it->x && (it + 1)->h != it->h)
      nearest = std::min(nearest, std::abs(it->x - x));
  return nearest < limit ? nearest : none;
}

double edge_clearance(const Terrain& terrain, const BallisticPath& path, double t_end) {
  double nearest = std::numeric_limits<double>::infinity();
  const std::vector<TerrainVertex>* profile = terrain.profile();
  if (!profile || path.vx == 0) return nearest;
  const std::vector<TerrainVertex>& v = *profile;
  const double x_lo = std::min(path.x(0), path.x(t_end)), x_hi = std::max(path.x(0), path.x(t_end));
  auto by_x = [](const TerrainVertex& a, double value) { return a.x < value; };
  for (auto it = std::lower_bound(v.begin(), v.end(), x_lo, by_x);
       it != v.end() && it + 1 != v.end() && it->x <= x_hi; ++it) {
    if ((it + 1)->x != it->x || (it + 1)->h == it->h) continue;
    const double t = (it->x - path.x0) / path.vx, vy = path.vy - path.g * t;
    const double above = path.y(t) - std::max(it->h, (it + 1)->h);
    nearest = std::min(nearest, above * std::abs(path.vx) / std::hypot(path.vx, vy));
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
