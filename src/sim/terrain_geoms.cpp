#include "hoplab/sim/terrain_geoms.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>

#include "hoplab/sim/ode_init.hpp"

namespace hoplab {

struct TerrainGeoms::Impl {
  const Terrain* terrain;
  double radius;
  double x_begin;
  dHeightfieldDataID heightfield = nullptr;
  dGeomID ground = nullptr;

  double sample_x(int i) const { return x_begin + i * heightfield_spacing; }
  static dReal height_sample(void* self, int x, int) {
    const Impl* impl = static_cast<const Impl*>(self);
    return impl->terrain->height(impl->sample_x(x)) - impl->radius;
  }
};

TerrainGeoms::TerrainGeoms(const Terrain& terrain, double foot_radius, double x_begin)
    : terrain_(terrain), impl_(std::make_unique<Impl>()) {
  ensure_ode_ready();
  impl_->terrain = &terrain;
  impl_->radius = foot_radius;
  impl_->x_begin = x_begin;
  double flat_height = 0;
  if (terrain.flat(&flat_height)) {
    impl_->ground = dCreatePlane(nullptr, 0, 1, 0, flat_height - foot_radius);  // y = h - r
    return;
  }
  const int samples = static_cast<int>(std::lround(heightfield_width / heightfield_spacing)) + 1;
  double lowest = INFINITY, highest = -INFINITY;
  for (int i = 0; i < samples; ++i) {
    const double h = Impl::height_sample(impl_.get(), i, 0);
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
  }
  impl_->heightfield = dGeomHeightfieldDataCreate();
  // Two samples across z (depth 1 m around the motion plane z = 0); thickness below the lowest
  // sample keeps the solid deep enough for any penetration of one step.
  dGeomHeightfieldDataBuildCallback(impl_->heightfield, impl_.get(), &Impl::height_sample,
                                    heightfield_width, 1.0, samples, 2, 1.0, 0.0, 1.0, 0);
  dGeomHeightfieldDataSetBounds(impl_->heightfield, lowest, highest);
  impl_->ground = dCreateHeightfield(nullptr, impl_->heightfield, 1);
  // The heightfield is centred on its position; local x = -width / 2 is sample 0.
  dGeomSetPosition(impl_->ground, x_begin + heightfield_width / 2, 0, 0);
}

TerrainGeoms::~TerrainGeoms() {
  dGeomDestroy(impl_->ground);
  if (impl_->heightfield) dGeomHeightfieldDataDestroy(impl_->heightfield);
}

std::optional<FootContact> TerrainGeoms::collide(dGeomID foot) const {
  dContactGeom contacts[4];
  const int n = dCollide(foot, impl_->ground, 4, contacts, sizeof(dContactGeom));
  if (n <= 0) return std::nullopt;
  const dContactGeom* deepest = &contacts[0];
  for (int i = 1; i < n; ++i)
    if (contacts[i].depth > deepest->depth) deepest = &contacts[i];
  FootContact c;
  c.point = Vec2(deepest->pos[0], deepest->pos[1]);
  c.normal = Vec2(deepest->normal[0], deepest->normal[1]).normalized();
  if (c.normal.y() < 0) c.normal = -c.normal;
  c.depth = deepest->depth;
  return c;
}

}  // namespace hoplab
