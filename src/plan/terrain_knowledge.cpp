#include "terrain_knowledge.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"

namespace hoplab {
namespace {

// A standard normal deviate from two raw 64-bit draws (Box-Muller), the same on every platform.
double standard_normal(std::mt19937_64& engine) {
  const double u1 = (static_cast<double>(engine() >> 11) + 0.5) * 0x1p-53;  // in (0, 1)
  const double u2 = static_cast<double>(engine() >> 11) * 0x1p-53;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

// Each run of vertices between risers raised by its own deviate.
void add_noise(std::vector<TerrainVertex>& vertices, double deviation, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  double offset = deviation * standard_normal(engine);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (i > 0 && vertices[i].x == vertices[i - 1].x)
      offset = deviation * standard_normal(engine);  // a riser: a new step
    vertices[i].h += offset;
  }
}

// The vertices up to `x_end`, then flat at the height there.
std::vector<TerrainVertex> cut_at(const std::vector<TerrainVertex>& vertices, double x_end) {
  const double h_end = PolylineTerrain(vertices).height(x_end);
  std::vector<TerrainVertex> out;
  for (const TerrainVertex& v : vertices)
    if (v.x < x_end) out.push_back(v);
  if (!out.empty() && out.back().x == x_end) out.pop_back();
  out.push_back({x_end, h_end});
  return out;
}

// The truth's gaps the map shows: those that begin before x_end (all without a horizon), one
// that runs on beyond x_end cut there (its far edge is not seen).
std::vector<GapInterval> known_gaps(const Terrain& truth, double x_end) {
  std::vector<GapInterval> out;
  if (const std::vector<GapInterval>* gaps = truth.gaps())
    for (const GapInterval& g : *gaps)
      if (g.begin < x_end) out.push_back({g.begin, std::min(g.end, x_end)});
  return out;
}

}  // namespace

bool knowledge_is_partial(const PlannerOptions& options) {
  return options.terrain_noise > 0 || std::isfinite(options.sensing_horizon);
}

GappedTerrain known_map(const Terrain& truth, const PlannerOptions& options, double x_cog) {
  const std::vector<TerrainVertex>* profile = truth.profile();
  if (!profile) {
    const bool noisy = options.terrain_noise > 0;
    throw InputError(noisy ? "terrain_noise" : "sensing_horizon",
                     std::string(noisy ? "0" : "none") +
                         " on a terrain without a profile (a function h(x) has no steps to "
                         "offset or cut)",
                     format_number(noisy ? options.terrain_noise : options.sensing_horizon));
  }
  std::vector<TerrainVertex> vertices = *profile;
  if (options.terrain_noise > 0) add_noise(vertices, options.terrain_noise, options.noise_seed);
  const double x_end = x_cog + options.sensing_horizon;  // +infinity without a horizon
  if (std::isfinite(x_end)) vertices = cut_at(vertices, x_end);
  // The profile already has the holes; cut again over it, each gap's corners are the same (the
  // floor kGapDepth below its nearer edges), and the planner's foothold rules see gaps().
  return GappedTerrain(std::make_shared<PolylineTerrain>(std::move(vertices)),
                       known_gaps(truth, x_end));
}

}  // namespace hoplab
