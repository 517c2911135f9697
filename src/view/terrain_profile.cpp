#include "hoplab/view/terrain_profile.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {

std::vector<ViewPoint> terrain_profile(const Terrain& terrain, double x_min, double x_max,
                                       double spacing) {
  if (!std::isfinite(x_min) || !std::isfinite(x_max) || !(x_max > x_min))
    throw InputError("terrain", "a profile over an x range with x_max > x_min",
                     "[" + format_number(x_min) + ", " + format_number(x_max) + "]");
  std::vector<ViewPoint> points{{x_min, terrain.height(x_min)}};
  // A profile that bends (more than flat ground's one vertex) is drawn through its vertices.
  const std::vector<TerrainVertex>* profile = terrain.profile();
  if (profile && profile->size() > 1) {
    for (const TerrainVertex& v : *profile)
      if (v.x > x_min && v.x < x_max) points.push_back({v.x, v.h});
  } else if (!terrain.flat(nullptr)) {
    spacing = std::max(spacing, (x_max - x_min) / 1e5);
    const auto count = static_cast<long>(std::ceil((x_max - x_min) / spacing));
    for (long i = 1; i < count; ++i) {
      const double x =
          x_min + (x_max - x_min) * static_cast<double>(i) / static_cast<double>(count);
      points.push_back({x, terrain.height(x)});
    }
  }
  points.push_back({x_max, terrain.height(x_max)});
  return points;
}

}  // namespace hoplab
