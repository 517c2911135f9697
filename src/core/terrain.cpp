#include "hoplab/core/terrain.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {

std::optional<double> Terrain::first_contact(const BallisticPath& path, double t_begin,
                                             double t_end) const {
  auto clearance = [&](double t) { return path.y(t) - height(path.x(t)); };
  if (clearance(t_begin) <= 0) return t_begin;
  double t = t_begin;
  while (t < t_end) {
    double speed = std::hypot(path.vx, path.vy - path.g * t);
    double dt = sample_spacing / std::max(speed, 1e-3);
    double t_next = std::min(t + dt, t_end);
    if (clearance(t_next) <= 0) {
      double above = t, below = t_next;  // bisection: clearance(above) > 0 >= clearance(below)
      while (below - above > 1e-14) {
        double mid = 0.5 * (above + below);
        (clearance(mid) > 0 ? above : below) = mid;
      }
      return below;
    }
    t = t_next;
  }
  return std::nullopt;
}

const GapInterval* gap_at(const Terrain& terrain, double x) {
  const std::vector<GapInterval>* gaps = terrain.gaps();
  if (!gaps) return nullptr;
  auto after = std::upper_bound(gaps->begin(), gaps->end(), x,
                                [](double value, const GapInterval& g) { return value < g.begin; });
  if (after == gaps->begin() || !(x <= (after - 1)->end)) return nullptr;
  return &*(after - 1);
}

double gap_rim(const Terrain& terrain, const GapInterval& gap) {
  // Heights are right-continuous: the ground before begin, and at end (after the riser up).
  return std::min(terrain.height(std::nextafter(gap.begin, -INFINITY)), terrain.height(gap.end));
}

bool Terrain::flat(double*) const {
  return false;
}

FlatTerrain::FlatTerrain(double height)
    : height_(require_finite("height", height)), profile_{{0.0, height_}} {}

std::optional<double> FlatTerrain::first_contact(const BallisticPath& path, double t_begin,
                                                 double t_end) const {
  // Larger root of y0 + vy t - g t^2/2 = h, the descending crossing.
  double a = 0.5 * path.g, b = -path.vy, c = height_ - path.y0;
  if (path.y(t_begin) <= height_) return t_begin;
  double disc = b * b - 4 * a * c;
  if (disc < 0) return std::nullopt;
  double t = (-b + std::sqrt(disc)) / (2 * a);
  if (t < t_begin || t > t_end) return std::nullopt;
  return t;
}

bool FlatTerrain::flat(double* height_out) const {
  if (height_out) *height_out = height_;
  return true;
}

}  // namespace hoplab
