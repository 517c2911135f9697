// The ground of a scene and the inputs a scene checks: time order, the leg from the metadata, and
// the profile the stance feet must stand on.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hoplab/core/errors.hpp"
#include "scene_detail.hpp"

namespace hoplab::detail {
namespace {

constexpr double kFootTolerance = 0.02;  // m: a stance foot farther from the profile is an error

double segment_distance(const ViewPoint& p, const ViewPoint& a, const ViewPoint& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
  double s = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(p.x - (a.x + s * dx), p.y - (a.y + s * dy));
}

// Distance from p to the profile (with its flat continuations beyond the ends), looking only at
// segments within `reach` in x (a nearer segment would be within reach anyway).
double profile_distance(const std::vector<ViewPoint>& terrain, const ViewPoint& p, double reach) {
  double best = INFINITY;
  if (p.x <= terrain.front().x) best = std::abs(p.y - terrain.front().y);
  if (p.x >= terrain.back().x) best = std::min(best, std::abs(p.y - terrain.back().y));
  auto first = std::lower_bound(terrain.begin(), terrain.end(), p.x - reach,
                                [](const ViewPoint& v, double x) { return v.x < x; });
  std::size_t i =
      first == terrain.begin() ? 0 : static_cast<std::size_t>(first - terrain.begin()) - 1;
  for (; i + 1 < terrain.size() && terrain[i].x <= p.x + reach; ++i)
    best = std::min(best, segment_distance(p, terrain[i], terrain[i + 1]));
  if (terrain.size() == 1) best = std::abs(p.y - terrain.front().y);
  return best;
}

}  // namespace

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void require_time_order(const std::vector<double>& t) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] < t[i - 1])
      throw InputError("run.trace", "rows in time order (t non-decreasing)",
                       "t = " + format_number(t[i]) + " s after t = " + format_number(t[i - 1]) +
                           " s at row " + std::to_string(i + 1));
}

LegParams leg_from_metadata(const nlohmann::json& metadata) {
  const nlohmann::json* leg = nullptr;
  if (metadata.is_object() && metadata.contains("model") && metadata["model"].is_object() &&
      metadata["model"].contains("leg"))
    leg = &metadata["model"]["leg"];
  if (!leg)
    throw InputError("leg",
                     "the leg's parameters for an articulated-leg trace (leg = hop.leg{...}, or "
                     "a trace from sim:run, whose metadata holds them)",
                     "none");
  try {
    return leg_from_json(*leg);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("leg", "complete leg parameters in the trace metadata",
                     std::string("model.leg (") + e.what() + ")");
  }
}

double ground_height(const std::vector<ViewPoint>& terrain, double x) {
  if (terrain.empty()) return 0.0;
  if (x < terrain.front().x) return terrain.front().y;
  auto after = std::upper_bound(terrain.begin(), terrain.end(), x,
                                [](double value, const ViewPoint& v) { return value < v.x; });
  if (after == terrain.end()) return terrain.back().y;
  const ViewPoint& b = *after;
  const ViewPoint& a = *(after - 1);
  if (b.x == a.x) return b.y;
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

std::vector<ViewPoint> checked_terrain(const std::vector<ViewPoint>& terrain,
                                       const std::vector<SceneFrame>& points) {
  double x0 = INFINITY, x1 = -INFINITY;
  for (const SceneFrame& f : points)
    for (double x : {f.cog.x, f.foot.x, f.hip.x}) x0 = std::min(x0, x), x1 = std::max(x1, x);
  const std::vector<ViewPoint> ground =
      terrain.empty() ? std::vector<ViewPoint>{{x0 - 1, 0.0}, {x1 + 1, 0.0}} : terrain;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    if (!std::isfinite(ground[i].x) || !std::isfinite(ground[i].y))
      throw InputError("terrain", "finite vertices", "vertex " + std::to_string(i + 1));
    if (i > 0 && ground[i].x < ground[i - 1].x)
      throw InputError(
          "terrain", "vertices in non-decreasing x",
          "x = " + format_number(ground[i].x) + " after " + format_number(ground[i - 1].x));
  }
  for (const SceneFrame& f : points) {
    if (!f.stance) continue;
    const double distance = profile_distance(ground, f.foot, kFootTolerance);
    if (distance > kFootTolerance)
      throw InputError("terrain must be the ground the run stood on (a stance foot within " +
                       format_number(kFootTolerance) + " m of it), got a profile " +
                       (std::isfinite(distance) ? short_number(distance) + " m" : "far") +
                       " from the foot at (" + short_number(f.foot.x) + ", " +
                       short_number(f.foot.y) + ") m, t = " + short_number(f.t) + " s");
  }
  return ground;
}

}  // namespace hoplab::detail
