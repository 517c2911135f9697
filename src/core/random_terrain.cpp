#include <random>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {

PolylineTerrain random_step_terrain(std::uint64_t seed, double length, double width,
                                    double max_height) {
  require_positive("length", length);
  if (!(length <= kMaxPosition))
    throw InputError("length", "<= 1e6 m (the models' coordinates)", format_number(length));
  require_positive("width", width);
  require_nonnegative("max_height", max_height);
  if (!(max_height <= 10))
    throw InputError("max_height", "<= 10 m (steps a leg could meet)", format_number(max_height));
  if (length / width > 1e6)
    throw InputError("width", "at least length / 1e6 = " + format_number(length / 1e6),
                     format_number(width));
  std::mt19937_64 generator(seed);
  std::vector<TerrainStep> steps{{0.0, 0.0}};
  for (double x = width; x < length; x += width) {
    // Uniform in [-1, 1] from the top 53 bits: the same on every standard library.
    double unit = static_cast<double>(generator() >> 11) * 0x1.0p-53 * 2 - 1;
    steps.push_back({x, unit * max_height});
  }
  return step_terrain(steps).made_by({{"kind", "random_steps"},
                                      {"seed", seed},
                                      {"length", length},
                                      {"width", width},
                                      {"max_height", max_height}});
}

}  // namespace hoplab
