#include "hoplab/core/polyline_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

constexpr double kMaxCoordinate = 1e9;  // m

// Larger root of the concave clearance a t^2 + b t + c (a < 0): the descending crossing.
std::optional<double> descending_root(double a, double b, double c) {
  if (a == 0) return b < 0 ? std::optional<double>(-c / b) : std::nullopt;
  double disc = b * b - 4 * a * c;
  if (disc < 0) return std::nullopt;
  // The larger root is (-b - sqrt(disc)) / (2a); for b <= 0 the same root as 2c / (-b + sqrt),
  // which avoids the cancellation.
  double sq = std::sqrt(disc);
  if (b > 0) return (-b - sq) / (2 * a);
  return -b + sq == 0 ? 0.0 : (2 * c) / (-b + sq);
}

// First contact before t_end of the path with the sloped piece from a to b (a.x < b.x, either
// may be infinite), in which the path is at t0, `entering` it then (else it starts inside).
// The clearance and the time spent in the piece are measured from where the path is at t0, so
// a piece far narrower than the rounding of x and t (a 5 cm spike 1e-20 m wide, issue 27) is met
// only when the path passes below its top: the slope never multiplies a distance longer than
// the piece. A slope too steep to multiply by the speed is the riser it is.
std::optional<double> piece_contact(const BallisticPath& path, TerrainVertex a, TerrainVertex b,
                                    double t0, double t_end, bool entering) {
  const bool flat = std::isinf(a.x) || std::isinf(b.x);
  const double s = flat ? 0.0 : (b.h - a.h) / (b.x - a.x);
  const bool forward = path.vx > 0;
  const double y0 = path.y(t0);
  if (!std::isfinite(s * path.vx))
    return y0 <= (forward ? b.h : a.h) ? std::optional(t0) : std::nullopt;
  double ground = forward ? a.h : b.h;  // where the path enters
  if (!entering && !flat)
    ground = a.h + (b.h - a.h) * std::clamp((path.x(t0) - a.x) / (b.x - a.x), 0.0, 1.0);
  // The time to the piece's exit (infinite beyond the last vertex).
  const double inside = entering && !flat
                            ? (b.x - a.x) / std::fabs(path.vx)
                            : std::max(0.0, ((forward ? b.x : a.x) - path.x(t0)) / path.vx);
  if (y0 <= ground) return t0;
  auto tau = descending_root(-0.5 * path.g, path.vy - path.g * t0 - s * path.vx, y0 - ground);
  if (tau && *tau >= 0 && *tau <= std::min(inside, t_end - t0)) return t0 + *tau;
  return std::nullopt;
}

}  // namespace

PolylineTerrain::PolylineTerrain(std::vector<TerrainVertex> vertices)
    : vertices_(std::move(vertices)) {
  if (vertices_.empty()) throw InputError("profile", "at least one point", "none");
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const std::string at = "[" + std::to_string(i + 1) + "]";
    // Finite is not enough: between -1e308 and 1e308 the differences overflow and the heights
    // become NaN (issue 27); 1e9 m keeps x resolved to 1e-7 m.
    for (auto [name, value] : {std::pair{"x", vertices_[i].x}, std::pair{"h", vertices_[i].h}})
      if (!(std::fabs(value) <= kMaxCoordinate))
        throw InputError(name + at, "a number in [-1e9, 1e9] m", format_number(value));
    if (i > 0 && vertices_[i].x < vertices_[i - 1].x)
      throw InputError(
          "x" + at,
          ">= the previous x = " + format_number(vertices_[i - 1].x) + " (points in increasing x)",
          format_number(vertices_[i].x));
    if (i > 1 && vertices_[i].x == vertices_[i - 2].x)
      throw InputError("x" + at, "shared by at most two points", format_number(vertices_[i].x));
  }
}

double PolylineTerrain::height(double x) const {
  // The first vertex with x_i > x; the segment before it holds x.
  auto after = std::upper_bound(vertices_.begin(), vertices_.end(), x,
                                [](double value, const TerrainVertex& v) { return value < v.x; });
  if (after == vertices_.begin()) return vertices_.front().h;
  if (after == vertices_.end()) return vertices_.back().h;
  const TerrainVertex& a = *(after - 1);
  const TerrainVertex& b = *after;
  return a.h + (b.h - a.h) * (x - a.x) / (b.x - a.x);
}

std::optional<double> PolylineTerrain::first_contact(const BallisticPath& path, double t_begin,
                                                     double t_end) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (path.y(t_begin) <= height(path.x(t_begin))) return t_begin;
  if (path.vx == 0) {
    double h = height(path.x0);
    auto t = descending_root(-0.5 * path.g, path.vy, path.y0 - h);
    if (t && *t >= t_begin && *t <= t_end) return std::max(*t, t_begin);
    return std::nullopt;
  }
  // Pieces in the direction of travel: sloped segments (xa, xb) and the risers between them.
  const int n = static_cast<int>(vertices_.size());
  const bool forward = path.vx > 0;
  auto time_at = [&](double x) { return (x - path.x0) / path.vx; };
  for (int step = 0; step <= n; ++step) {
    int i = forward ? step : n - step;  // piece i lies between vertex i-1 and vertex i
    double xa = i == 0 ? -inf : vertices_[i - 1].x;
    double xb = i == n ? inf : vertices_[i].x;
    double ha = i == 0 ? vertices_[0].h : vertices_[i - 1].h;
    double hb = i == n ? vertices_[n - 1].h : vertices_[i].h;
    double entry_x = forward ? xa : xb, exit_x = forward ? xb : xa;
    double t0 = std::max(t_begin, std::isinf(entry_x) ? -inf : time_at(entry_x));
    double t1 = std::min(t_end, std::isinf(exit_x) ? inf : time_at(exit_x));
    if (t1 < t_begin) continue;
    if (t0 > t_end) break;
    if (xa == xb) {  // a riser: contact if the path meets its face on entering
      if (path.y(t0) <= (forward ? hb : ha)) return t0;
      continue;
    }
    // (t0 > t1 for a piece narrower than the rounding of the times: it is tried at t0.)
    const bool entering = !std::isinf(entry_x) && time_at(entry_x) >= t_begin;
    if (auto t = piece_contact(path, {xa, ha}, {xb, hb}, t0, t_end, entering)) return t;
  }
  return std::nullopt;
}

bool PolylineTerrain::flat(double* height_out) const {
  for (const auto& v : vertices_)
    if (v.h != vertices_.front().h) return false;
  if (height_out) *height_out = vertices_.front().h;
  return true;
}

PolylineTerrain PolylineTerrain::made_by(nlohmann::json origin) && {
  origin_ = std::move(origin);
  return std::move(*this);
}

PolylineTerrain step_terrain(const std::vector<TerrainStep>& steps) {
  if (steps.empty()) throw InputError("steps", "a non-empty list of {x=, h=}", "{}");
  std::vector<TerrainVertex> vertices{{steps[0].x, steps[0].h}};
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const std::string at = "[" + std::to_string(i + 1) + "].x";
    if (!(steps[i].x > steps[i - 1].x))
      throw InputError("steps" + at, "> the previous x = " + format_number(steps[i - 1].x),
                       format_number(steps[i].x));
    vertices.push_back({steps[i].x, steps[i - 1].h});
    vertices.push_back({steps[i].x, steps[i].h});
  }
  return PolylineTerrain(std::move(vertices)).made_by({{"kind", "steps"}, {"steps", steps.size()}});
}

}  // namespace hoplab
