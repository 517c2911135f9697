#include "hoplab/sim/terrain_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoplab {
namespace {

constexpr long kSamplesPerChunk = 1000;  // 1 m of samples at 1 mm

// Unit normal out of the ground of the profile segment a -> b (a before b in x): the left
// normal of b - a, up on a slope, towards the lower side on a riser.
Vec2 segment_normal(const TerrainVertex& a, const TerrainVertex& b) {
  const Vec2 n(-(b.h - a.h), b.x - a.x);
  return n / n.norm();
}

// The point of segment a -> b closest to p, at parameter w in [0, 1].
struct SegmentPoint {
  Vec2 q;
  double w, distance;
};
SegmentPoint closest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double w = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  const Vec2 q = a + w * d;
  return {q, w, (p - q).norm()};
}

}  // namespace

TerrainContact::TerrainContact(const Terrain& terrain, double foot_radius)
    : terrain_(terrain), profile_(terrain.profile()), radius_(foot_radius) {}

const std::vector<double>& TerrainContact::samples(long chunk) const {
  auto it = chunks_.find(chunk);
  if (it != chunks_.end()) return it->second;
  std::vector<double> heights(kSamplesPerChunk);
  for (long i = 0; i < kSamplesPerChunk; ++i)
    heights[i] =
        terrain_.height(static_cast<double>(chunk * kSamplesPerChunk + i) * sample_spacing);
  return chunks_.emplace(chunk, std::move(heights)).first->second;
}

void TerrainContact::vertices_near(double x_min, double x_max,
                                   std::vector<TerrainVertex>& out) const {
  out.clear();
  if (!profile_) {
    const long first = static_cast<long>(std::floor(x_min / sample_spacing)) - 1;
    const long last = static_cast<long>(std::ceil(x_max / sample_spacing)) + 1;
    for (long j = first; j <= last; ++j) {
      const long chunk = static_cast<long>(std::floor(static_cast<double>(j) / kSamplesPerChunk));
      const double h = samples(chunk)[j - chunk * kSamplesPerChunk];
      out.push_back({static_cast<double>(j) * sample_spacing, h - radius_});
    }
    return;
  }
  const std::vector<TerrainVertex>& v = *profile_;
  auto by_x = [](const TerrainVertex& a, double value) { return a.x < value; };
  auto begin = std::lower_bound(v.begin(), v.end(), x_min, by_x);
  auto end = std::upper_bound(v.begin(), v.end(), x_max,
                              [](double value, const TerrainVertex& a) { return value < a.x; });
  // One vertex beyond the range on each side, or the constant height beyond the profile's ends.
  if (begin != v.begin()) --begin;
  if (end != v.end()) ++end;
  if (begin->x >= x_min) out.push_back({x_min - 1, begin->h - radius_});
  for (auto it = begin; it != end; ++it) out.push_back({it->x, it->h - radius_});
  if (out.back().x <= x_max) out.push_back({x_max + 1, out.back().h});
}

FootContact TerrainContact::nearest(const Vec2& p, double reach) const {
  vertices_near(p.x() - reach, p.x() + reach, scratch_);
  const std::vector<TerrainVertex>& v = scratch_;
  FootContact c;
  double best = std::numeric_limits<double>::infinity(), ground = v.front().h;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const Vec2 a(v[i].x, v[i].h), b(v[i + 1].x, v[i + 1].h), d = b - a;
    const SegmentPoint s = closest_on_segment(a, b, p);
    if (s.distance < best)
      best = s.distance, c.point = s.q, c.normal = segment_normal(v[i], v[i + 1]);
    // The lowered height under p (right-continuous at a riser).
    if (v[i].x <= p.x() && p.x() < v[i + 1].x) ground = a.y() + (p.x() - a.x()) / d.x() * d.y();
  }
  const bool inside = p.y() < ground;
  if (!inside && best > 0) c.normal = (p - c.point) / best;
  c.clearance = (inside ? -best : std::min(best, reach)) - radius_;
  return c;
}

std::optional<FootContact> TerrainContact::contact(const Vec2& foot, double margin) const {
  FootContact c = nearest(foot, 1.000001 * radius_ + margin);
  if (!(c.clearance <= margin)) return std::nullopt;
  return c;
}

std::vector<FootContact> TerrainContact::contacts(const Vec2& p, double margin) const {
  std::vector<FootContact> out;
  const std::optional<FootContact> nearest_contact = contact(p, margin);
  if (!nearest_contact) return out;
  out.push_back(*nearest_contact);
  // The other segments within the margin (contact() left their vertices in scratch_).
  const std::vector<TerrainVertex>& v = scratch_;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const SegmentPoint s = closest_on_segment({v[i].x, v[i].h}, {v[i + 1].x, v[i + 1].h}, p);
    if (!(s.distance > 0)) continue;
    // Along a segment the side of its line tells inside from outside; at a vertex (a convex
    // corner, rounded) the foot is outside.
    const bool along = s.w > 0 && s.w < 1;
    const Vec2 normal = along ? segment_normal(v[i], v[i + 1]) : (p - s.q) / s.distance;
    const double clearance = (along ? (p - s.q).dot(normal) : s.distance) - radius_;
    if (!(clearance <= margin)) continue;
    const bool seen = std::any_of(out.begin(), out.end(), [&](const FootContact& c) {
      return c.normal.dot(normal) > 1 - 1e-9;
    });
    if (!seen) out.push_back({s.q, normal, clearance});
  }
  return out;
}

double TerrainContact::highest(double x_min, double x_max) const {
  double h = std::max(terrain_.height(x_min), terrain_.height(x_max));
  vertices_near(x_min, x_max, scratch_);
  for (const TerrainVertex& v : scratch_)
    if (v.x >= x_min && v.x <= x_max) h = std::max(h, v.h + radius_);
  return h;
}

}  // namespace hoplab
