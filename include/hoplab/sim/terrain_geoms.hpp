#pragma once
// The terrain as ODE collision geometry for the foot sphere: a plane for a flat Terrain, a
// heightfield sampled from Terrain::height every `heightfield_spacing` otherwise (linear between
// samples, so a step edge becomes a ramp one spacing wide). The surface is lowered by the foot
// radius, so the sphere touches it when its centre, the foot point, reaches the terrain height.
#include <memory>
#include <optional>

#include "hoplab/core/terrain.hpp"
#include "hoplab/leg/params.hpp"

typedef struct dxGeom* dGeomID;

namespace hoplab {

struct FootContact {
  Vec2 point;    // contact point on the lowered surface
  Vec2 normal;   // unit surface normal, pointing up (out of the ground)
  double depth;  // penetration (m)
};

class TerrainGeoms {
 public:
  // The heightfield covers x in [x_begin, x_begin + heightfield_width].
  TerrainGeoms(const Terrain& terrain, double foot_radius, double x_begin);
  ~TerrainGeoms();
  TerrainGeoms(const TerrainGeoms&) = delete;
  TerrainGeoms& operator=(const TerrainGeoms&) = delete;

  // dCollide of the foot geom with the ground; nullopt without contact.
  std::optional<FootContact> collide(dGeomID foot) const;
  const Terrain& terrain() const { return terrain_; }

  static constexpr double heightfield_spacing = 1e-3;  // m
  static constexpr double heightfield_width = 100;     // m

 private:
  struct Impl;
  const Terrain& terrain_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoplab
