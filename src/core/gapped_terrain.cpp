#include "hoplab/core/gapped_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {
namespace {

// The height of a profile just before x (the lower end of a riser at x) and at x (right-
// continuous, the upper end), with the constant heights beyond its ends.
double height_before(const std::vector<TerrainVertex>& v, double x) {
  auto it = std::lower_bound(v.begin(), v.end(), x,
                             [](const TerrainVertex& a, double value) { return a.x < value; });
  if (it == v.begin()) return v.front().h;
  if (it == v.end()) return v.back().h;
  if (it->x == x) return it->h;
  const TerrainVertex& a = *(it - 1);
  return a.h + (it->h - a.h) * (x - a.x) / (it->x - a.x);
}

double height_from(const std::vector<TerrainVertex>& v, double x) {
  auto it = std::upper_bound(v.begin(), v.end(), x,
                             [](double value, const TerrainVertex& a) { return value < a.x; });
  if (it == v.begin()) return v.front().h;
  if (it == v.end() || (it - 1)->x == x) return (it - 1)->h;
  const TerrainVertex& a = *(it - 1);
  return a.h + (it->h - a.h) * (x - a.x) / (it->x - a.x);
}

// Checks each gap and sorts them by begin; errors name a gap by its place in the given list.
void check_gaps(std::vector<GapInterval>& gaps, const Terrain& base) {
  const std::vector<TerrainVertex>* profile = base.profile();
  const std::vector<GapInterval>* own = base.gaps();
  std::vector<std::size_t> given(gaps.size());
  for (std::size_t i = 0; i < gaps.size(); ++i) given[i] = i;
  auto name = [](std::size_t i) { return "gaps[" + std::to_string(i + 1) + "]"; };
  auto text = [](const GapInterval& g) {
    return "{" + format_number(g.begin) + ", " + format_number(g.end) + "}";
  };
  const double span = profile ? profile->back().x - profile->front().x : 0.0;
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    const GapInterval& g = gaps[i];
    if (!(std::fabs(g.begin) <= kMaxPosition && std::fabs(g.end) <= kMaxPosition))
      throw InputError(name(i), "{begin, end} within [-1e6, 1e6] m", text(g));
    if (!(g.begin < g.end)) throw InputError(name(i), "{begin, end} with begin < end", text(g));
    if (span > 0 && !(g.end - g.begin < span))
      throw InputError(
          name(i), "narrower than the terrain (its profile spans " + format_number(span) + " m)",
          text(g));
    // The base's own gaps (a mixed terrain's) stay; a new one must keep apart from them.
    if (!own) continue;
    auto near = std::lower_bound(own->begin(), own->end(), g.begin,
                                 [](const GapInterval& a, double value) { return a.end < value; });
    if (near != own->end() && near->begin <= g.end)
      throw InputError(
          name(i), "apart from the terrain's own gaps (" + text(*near) + " overlaps or touches it)",
          text(g));
  }
  std::sort(given.begin(), given.end(),
            [&](std::size_t a, std::size_t b) { return gaps[a].begin < gaps[b].begin; });
  std::vector<GapInterval> sorted;
  for (std::size_t k = 0; k < given.size(); ++k) {
    const GapInterval& g = gaps[given[k]];
    if (k > 0 && !(g.begin > sorted.back().end))
      throw InputError(name(given[k]),
                       "apart from the other gaps (" + name(given[k - 1]) + " = " +
                           text(gaps[given[k - 1]]) + " overlaps or touches it)",
                       text(g));
    sorted.push_back(g);
  }
  gaps = std::move(sorted);
}

}  // namespace

GappedTerrain::GappedTerrain(std::shared_ptr<const Terrain> base, std::vector<GapInterval> gaps)
    : base_(std::move(base)), cut_(std::move(gaps)) {
  if (!base_) throw InputError("terrain", "a terrain", "none");
  check_gaps(cut_, *base_);
  for (const GapInterval& g : cut_) floors_.push_back(floor_of(g));
  gaps_ = cut_;
  if (const std::vector<GapInterval>* own = base_->gaps()) {
    gaps_.insert(gaps_.end(), own->begin(), own->end());
    std::sort(gaps_.begin(), gaps_.end(),
              [](const GapInterval& a, const GapInterval& b) { return a.begin < b.begin; });
  }
  const std::vector<TerrainVertex>* profile = base_->profile();
  if (!profile) return;
  // The base's vertices outside the gaps, and each gap's corners: down at begin, up at end.
  std::vector<TerrainVertex> vertices;
  auto next = profile->begin();
  for (std::size_t i = 0; i < cut_.size(); ++i) {
    const GapInterval& g = cut_[i];
    for (; next != profile->end() && next->x < g.begin; ++next) vertices.push_back(*next);
    vertices.push_back({g.begin, height_before(*profile, g.begin)});
    vertices.push_back({g.begin, floors_[i]});
    vertices.push_back({g.end, floors_[i]});
    vertices.push_back({g.end, height_from(*profile, g.end)});
    while (next != profile->end() && next->x <= g.end) ++next;
  }
  vertices.insert(vertices.end(), next, profile->end());
  polyline_.emplace(std::move(vertices));
}

double GappedTerrain::floor_of(const GapInterval& gap) const {
  if (const std::vector<TerrainVertex>* profile = base_->profile())
    return std::min(height_before(*profile, gap.begin), height_from(*profile, gap.end)) - kGapDepth;
  return std::min(base_->height(gap.begin), base_->height(gap.end)) - kGapDepth;
}

double GappedTerrain::height(double x) const {
  if (polyline_) return polyline_->height(x);
  // Right-continuous like a profile: the floor from begin on, the ground again at end.
  auto after = std::upper_bound(cut_.begin(), cut_.end(), x,
                                [](double value, const GapInterval& g) { return value < g.begin; });
  if (after != cut_.begin() && x < (after - 1)->end)
    return floors_[static_cast<std::size_t>(after - 1 - cut_.begin())];
  return base_->height(x);
}

std::optional<double> GappedTerrain::first_contact(const BallisticPath& path, double t_begin,
                                                   double t_end) const {
  if (polyline_) return polyline_->first_contact(path, t_begin, t_end);
  return Terrain::first_contact(path, t_begin, t_end);
}

bool GappedTerrain::flat(double* height_out) const {
  return cut_.empty() && base_->flat(height_out);
}

namespace {
nlohmann::json gap_list(const std::vector<GapInterval>& gaps) {
  nlohmann::json list = nlohmann::json::array();
  for (const GapInterval& g : gaps) list.push_back({g.begin, g.end});
  return list;
}
}  // namespace

nlohmann::json GappedTerrain::identity() const {
  nlohmann::json base = base_->identity();
  if (base.is_null()) return nullptr;
  return {{"gaps", gap_list(cut_)}, {"base", std::move(base)}};
}

nlohmann::json GappedTerrain::origin() const {
  if (!origin_.is_null()) return origin_;
  return {{"kind", "with_gaps"}, {"gaps", gap_list(cut_)}, {"base", base_->origin()}};
}

GappedTerrain GappedTerrain::made_by(nlohmann::json origin) && {
  origin_ = std::move(origin);
  return std::move(*this);
}

}  // namespace hoplab
