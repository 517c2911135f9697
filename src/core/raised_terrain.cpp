#include "hoplab/core/raised_terrain.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {

RaisedTerrain::RaisedTerrain(std::shared_ptr<const Terrain> base, double offset)
    : base_(std::move(base)), offset_(require_finite("offset", offset)) {
  if (!base_) throw InputError("terrain", "a terrain", "none");
  if (const std::vector<TerrainVertex>* base_profile = base_->profile()) {
    has_profile_ = true;
    for (const TerrainVertex& v : *base_profile) profile_.push_back({v.x, v.h + offset_});
  }
}

std::optional<double> RaisedTerrain::first_contact(const BallisticPath& path, double t_begin,
                                                   double t_end) const {
  BallisticPath lowered = path;
  lowered.y0 -= offset_;
  return base_->first_contact(lowered, t_begin, t_end);
}

bool RaisedTerrain::flat(double* height_out) const {
  if (!base_->flat(height_out)) return false;
  if (height_out) *height_out += offset_;
  return true;
}

nlohmann::json RaisedTerrain::identity() const {
  nlohmann::json base = base_->identity();
  if (base.is_null()) return nullptr;
  return {{"raised_by", offset_}, {"base", std::move(base)}};
}

std::shared_ptr<const Terrain> raised_terrain(std::shared_ptr<const Terrain> base, double offset) {
  if (!base) base = std::make_shared<FlatTerrain>(0.0);
  if (offset == 0) return base;
  double height = 0;
  if (base->flat(&height)) return std::make_shared<FlatTerrain>(height + offset);
  return std::make_shared<RaisedTerrain>(std::move(base), offset);
}

}  // namespace hoplab
