#pragma once
// A terrain raised by a constant offset (lowered when it is negative): the ground of a disturbed
// stance in a viability study (analysis/terrain_robustness.hpp). raised_terrain() of a flat
// ground is a flat ground again, so SLIP keeps its closed-form touchdown.
#include <memory>
#include <vector>

#include "hoplab/core/terrain.hpp"

namespace hoplab {

class RaisedTerrain final : public Terrain {
 public:
  RaisedTerrain(std::shared_ptr<const Terrain> base, double offset);
  double height(double x) const override { return base_->height(x) + offset_; }
  // The base's first contact of the path lowered by the offset.
  std::optional<double> first_contact(const BallisticPath& path, double t_begin,
                                      double t_end) const override;
  bool flat(double* height_out) const override;
  bool thread_safe() const override { return base_->thread_safe(); }
  // The offset and the base's identity (null when the base has none).
  nlohmann::json identity() const override;
  // The base's profile raised (nullptr when the base has none).
  const std::vector<TerrainVertex>* profile() const override {
    return has_profile_ ? &profile_ : nullptr;
  }
  const std::vector<GapInterval>* gaps() const override { return base_->gaps(); }

 private:
  std::shared_ptr<const Terrain> base_;
  double offset_;
  bool has_profile_ = false;
  std::vector<TerrainVertex> profile_;
};

// `base` raised by `offset` (m): base itself for 0, a FlatTerrain for a flat base.
std::shared_ptr<const Terrain> raised_terrain(std::shared_ptr<const Terrain> base, double offset);

}  // namespace hoplab
