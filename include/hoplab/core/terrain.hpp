#pragma once
// Ground profile y = height(x). Models ask it for the height under the foot and for the first
// contact of a point on a ballistic path (the foot in flight). FlatTerrain answers in closed
// form; other profiles (polyline_terrain.hpp: steps, CSV profiles, random steps; lua/ wraps Lua
// functions) refine first_contact or rely on the sampled default. A piecewise-linear terrain
// also gives its exact profile (profile()), from which the simulation builds its contact
// geometry, the models find step edges and the views draw it: code asks a terrain what it is
// through this interface (flat, profile, identity), never through its class.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace hoplab {

// A point in free flight: p(t) = (x0 + vx t, y0 + vy t - g t^2 / 2).
struct BallisticPath {
  double x0, y0, vx, vy, g;
  double x(double t) const { return x0 + vx * t; }
  double y(double t) const { return y0 + vy * t - 0.5 * g * t * t; }
};

// A vertex of a piecewise-linear profile: height h (m) at x (m).
struct TerrainVertex {
  double x, h;
};

// A hole in the ground, [begin, end] (m), where no foothold is allowed (gapped_terrain.hpp).
struct GapInterval {
  double begin, end;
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
  // The exact profile of a piecewise-linear terrain: vertices in non-decreasing x, heights linear
  // between them and constant beyond the first and the last, two vertices at one x a vertical
  // riser (a step edge). nullptr when the terrain has no such profile (a Lua function h(x)).
  virtual const std::vector<TerrainVertex>* profile() const { return nullptr; }
  // The terrain's gaps in increasing x, disjoint: where no foothold is allowed (a touchdown there
  // is the failure in_gap, the planner keeps its footholds clear of their edges); the height
  // inside one is a deep floor (kGapDepth). nullptr when the terrain has none.
  virtual const std::vector<GapInterval>* gaps() const { return nullptr; }

  // What the heights of a terrain without a profile depend on, for a study's checkpoint (a Lua
  // function's code and the values it reads); null when the terrain cannot tell.
  virtual nlohmann::json identity() const { return nullptr; }
  // How the terrain was made, for the sidecars of the files it helps compute: its kind and the
  // parameters that make it again ({"kind": "random_steps", "seed": 7, "length": 10, ...}, a CSV
  // file's name and CRC-32); null when it does not know.
  virtual nlohmann::json origin() const { return nullptr; }
  static constexpr double sample_spacing = 1e-3;  // m
};

// The gap of `terrain` that holds x (begin <= x <= end), or nullptr.
const GapInterval* gap_at(const Terrain& terrain, double x);
// The height of a gap's lower edge: a point below it between begin and end is in the hole.
double gap_rim(const Terrain& terrain, const GapInterval& gap);

class FlatTerrain final : public Terrain {
 public:
  explicit FlatTerrain(double height = 0.0);
  double height(double) const override { return height_; }
  std::optional<double> first_contact(const BallisticPath& path, double t_begin,
                                      double t_end) const override;
  bool flat(double* height_out) const override;
  const std::vector<TerrainVertex>* profile() const override { return &profile_; }
  nlohmann::json origin() const override { return {{"kind", "flat"}, {"height", height_}}; }

 private:
  double height_;
  std::vector<TerrainVertex> profile_;  // one vertex: the same height everywhere
};

}  // namespace hoplab
