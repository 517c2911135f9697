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

}  // namespace hoplab
