#pragma once
// The foot against the terrain in closed form, without ODE's collision: the foot is a sphere of
// radius r whose centre is the foot point, against the terrain profile lowered by r, so on level
// ground the foot point touches at the terrain height (the paper's point foot) and at a step
// edge the sphere rounds the corner, and meets a riser's face. A terrain with an exact profile
// (flat, steps, CSV, random steps; Terrain::profile()) is used as it is, with no window and
// nothing built per run; a terrain without one (a Lua function h(x)) is sampled every
// `sample_spacing` into the same line segments, 1 m at a time as the foot reaches it.
#include <map>
#include <optional>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/leg/params.hpp"

namespace hoplab {

struct FootContact {
  Vec2 point;        // nearest point of the lowered profile
  Vec2 normal;       // unit surface normal there, out of the ground (up on level ground)
  double clearance;  // signed: distance to the lowered profile minus r, < 0 inside the sphere
};

class TerrainContact {
 public:
  TerrainContact(const Terrain& terrain, double foot_radius);

  // The contact of a foot at `foot`, or nullopt when the sphere is more than `margin` (m) off
  // the ground.
  std::optional<FootContact> contact(const Vec2& foot, double margin = 0) const;
  // Every contact of a foot at `foot` within `margin` (m) of the ground, one per profile segment
  // the sphere touches (a foot in the corner at a riser's foot touches both the tread and the
  // face), those with the same normal merged; the deepest first. Empty when none.
  std::vector<FootContact> contacts(const Vec2& foot, double margin) const;
  // The highest ground for x in [x_min, x_max] (m).
  double highest(double x_min, double x_max) const;
  // The nearest point of the ground to a foot at `foot`, with its signed clearance (on level
  // ground: foot y - h): exact where the foot's distance to the lowered profile is below
  // `reach` (m); elsewhere the clearance is at least reach - r.
  FootContact nearest(const Vec2& foot, double reach) const;

  static constexpr double sample_spacing = 1e-3;  // m, for a terrain without a profile

 private:
  // The profile's vertices with x in [x_min, x_max] and one on either side, lowered by r.
  void vertices_near(double x_min, double x_max, std::vector<TerrainVertex>& out) const;
  const std::vector<double>& samples(long chunk) const;

  const Terrain& terrain_;
  const std::vector<TerrainVertex>* profile_;  // nullptr: sampled
  double radius_;
  mutable std::map<long, std::vector<double>> chunks_;  // sampled heights per metre of x
  mutable std::vector<TerrainVertex> scratch_;
};

}  // namespace hoplab
