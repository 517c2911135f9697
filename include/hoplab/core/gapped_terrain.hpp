#pragma once
// A terrain with holes: inside each gap [begin, end] the ground is a deep floor, kGapDepth below
// the lower of the gap's two edges, with vertical risers at the edges. A base with an exact
// profile gives an exact profile again (its vertices with the gap's four corners spliced in), so
// the simulation's contact, the edge rules (the gap's edges are risers) and the views see the
// hole; a base without one (a Lua function h(x)) is sampled as before. Terrain::gaps() tells the
// models and the planner where no foothold is allowed: a touchdown there is the failure in_gap.
#include <memory>
#include <optional>
#include <vector>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/core/terrain.hpp"

namespace hoplab {

// m: a gap's floor lies this far below the lower of its two edges, deeper than any leg reaches.
inline constexpr double kGapDepth = 2.0;

class GappedTerrain final : public Terrain {
 public:
  // `gaps` in any order. Each finite within +-1e6 m, begin < end, narrower than the base's
  // profile where that spans a length, and apart from the others and from the base's own gaps
  // (no overlap, no shared edge), which stay; throws InputError("gaps[i]" ...) naming the gap
  // as given.
  GappedTerrain(std::shared_ptr<const Terrain> base, std::vector<GapInterval> gaps);

  double height(double x) const override;
  std::optional<double> first_contact(const BallisticPath& path, double t_begin,
                                      double t_end) const override;
  bool flat(double* height_out) const override;
  bool thread_safe() const override { return base_->thread_safe(); }
  const std::vector<TerrainVertex>* profile() const override {
    return polyline_ ? &polyline_->vertices() : nullptr;
  }
  const std::vector<GapInterval>* gaps() const override { return &gaps_; }
  // The gaps and the base's identity (null when the base has none).
  nlohmann::json identity() const override;
  // As made (made_by), else {"kind": "with_gaps", "gaps": [[begin, end], ...], "base": ...}.
  nlohmann::json origin() const override;
  // The same terrain, recorded as made by `origin`.
  GappedTerrain made_by(nlohmann::json origin) &&;

 private:
  double floor_of(const GapInterval& gap) const;

  std::shared_ptr<const Terrain> base_;
  std::vector<GapInterval> cut_;             // the gaps cut here, sorted
  std::vector<double> floors_;               // the floor height of each of them
  std::vector<GapInterval> gaps_;            // those and the base's own (gaps())
  std::optional<PolylineTerrain> polyline_;  // the profile with the holes, when the base has one
  nlohmann::json origin_;
};

}  // namespace hoplab
