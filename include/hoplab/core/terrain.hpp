#pragma once
// Ground profile y = height(x). Models ask it for the height under the foot and for the first
// contact of a point on a ballistic path (the foot in flight). FlatTerrain answers in closed
// form; other profiles (plan/ adds steps, CSV profiles, random steps; lua/ wraps Lua functions)
// refine first_contact or rely on the sampled default.
#include <optional>

namespace hoplab {

// A point in free flight: p(t) = (x0 + vx t, y0 + vy t - g t^2 / 2).
struct BallisticPath {
  double x0, y0, vx, vy, g;
  double x(double t) const { return x0 + vx * t; }
  double y(double t) const { return y0 + vy * t - 0.5 * g * t * t; }
};

class Terrain {
 public:
  virtual ~Terrain() = default;
  virtual double height(double x) const = 0;
  // First t in [t_begin, t_end] where the path is at or below the ground, or nullopt. The
  // default samples the path every `sample_spacing` metres of travel and bisects the first
  // crossing to 1e-14 s, so a profile feature narrower than the spacing can be missed.
  virtual std::optional<double> first_contact(const BallisticPath& path, double t_begin,
                                              double t_end) const;
  // True for a flat profile, with its height.
  virtual bool flat(double* height_out) const;
  // False when height() may only be called from the thread that made the terrain (Lua).
  virtual bool thread_safe() const { return true; }

  static constexpr double sample_spacing = 1e-3;  // m
};

class FlatTerrain final : public Terrain {
 public:
  explicit FlatTerrain(double height = 0.0);
  double height(double) const override { return height_; }
  std::optional<double> first_contact(const BallisticPath& path, double t_begin,
                                      double t_end) const override;
  bool flat(double* height_out) const override;

 private:
  double height_;
};

}  // namespace hoplab
