#pragma once
// A ground profile given as a polyline: heights linear between vertices, constant beyond the
// first and last vertex. Two vertices at the same x make a vertical riser, so the piecewise
// constant steps of Fig. 4 are polylines too. First contact of a ballistic point (the foot) is
// solved in closed form segment by segment: a parabola against a line is a quadratic.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"

namespace hoplab {

// One level of a step profile: height h from x on (until the next step).
struct TerrainStep {
  double x, h;
};

class PolylineTerrain final : public Terrain {
 public:
  // Vertices in non-decreasing x, at most two at the same x, |x| and |h| at most 1e9 m; throws
  // InputError otherwise.
  PolylineTerrain(std::vector<TerrainVertex> vertices);

  // Right-continuous at a riser: the height after the step.
  double height(double x) const override;
  std::optional<double> first_contact(const BallisticPath& path, double t_begin,
                                      double t_end) const override;
  bool flat(double* height_out) const override;
  const std::vector<TerrainVertex>* profile() const override { return &vertices_; }
  nlohmann::json origin() const override { return origin_; }

  const std::vector<TerrainVertex>& vertices() const { return vertices_; }
  // The same profile, recorded as made by `origin` (origin()).
  PolylineTerrain made_by(nlohmann::json origin) &&;

 private:
  std::vector<TerrainVertex> vertices_;
  nlohmann::json origin_;
};

// Piecewise constant: h = steps[i].h for steps[i].x <= x < steps[i+1].x, and steps[0].h
// before the first step (hop.terrain.steps).
PolylineTerrain step_terrain(const std::vector<TerrainStep>& steps);

// Random steps of `width` over [0, length]: flat at 0 for the first width (the run-up), then a
// height uniform in [-max_height, max_height] per step, from a 64-bit Mersenne Twister seeded
// with `seed` (the same seed gives the same terrain on every machine). length <= 1e6 m,
// max_height <= 10 m.
PolylineTerrain random_step_terrain(std::uint64_t seed, double length, double width,
                                    double max_height);

// A profile from a CSV file with a header naming columns x and h (m) (hop.terrain.from_csv).
PolylineTerrain read_terrain_csv(const std::string& path);

}  // namespace hoplab
