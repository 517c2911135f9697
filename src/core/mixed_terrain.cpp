#include "hoplab/core/mixed_terrain.hpp"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {
namespace {

enum class Kind { level, step, slope, gap, stairs };

void check_shape(const MixedTerrainShape& s) {
  require_positive("length", s.length);
  if (!(s.length <= kMaxPosition)) throw InputError("length", "<= 1e6 m", format_number(s.length));
  require_positive("segment", s.segment);
  if (!(s.length / s.segment <= 1e5))
    throw InputError("segment", "at least length / 1e5 = " + format_number(s.length / 1e5) + " m",
                     format_number(s.segment));
  if (!(s.max_height >= 0 && s.max_height <= 10))
    throw InputError("max_height", "in [0, 10] m", format_number(s.max_height));
  if (!(s.max_slope >= 0 && s.max_slope < std::acos(0.0)))
    throw InputError("max_slope", "in [0, pi/2) (a slope no steeper than vertical)",
                     format_number(s.max_slope));
  if (!(s.max_gap >= 0 && s.max_gap <= s.segment / 2))
    throw InputError("max_gap",
                     "in [0, segment / 2 = " + format_number(s.segment / 2) +
                         "] m (a gap narrower than its segment, ground on both sides)",
                     format_number(s.max_gap));
  if (!(s.stair_rise >= 0 && s.stair_rise <= 10))
    throw InputError("stair_rise", "in [0, 10] m", format_number(s.stair_rise));
  if (!(s.stair_run > 0 && s.stair_run <= s.segment))
    throw InputError("stair_run", "in (0, segment = " + format_number(s.segment) + "] m",
                     format_number(s.stair_run));
  if (s.stair_rise > 0 && !(s.length / s.stair_run <= 1e6))  // at most 1e6 stairs in all
    throw InputError("stair_run", "at least length / 1e6 = " + format_number(s.length / 1e6) + " m",
                     format_number(s.stair_run));
}

// Draws from the generator the same way on every standard library.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : generator_(seed) {}
  double unit() { return static_cast<double>(generator_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double symmetric(double max) { return (2 * unit() - 1) * max; }                // [-max, max)
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(unit() * n); }

 private:
  std::mt19937_64 generator_;
};

// The terrain grown one segment at a time from x = 0, height h.
struct Builder {
  const MixedTerrainShape& s;
  Draw draw;
  std::vector<TerrainVertex> vertices{{0.0, 0.0}};
  std::vector<GapInterval> gaps;
  double h = 0;

  // A corner of the profile (a repeated point is left out: at most two vertices share an x).
  void corner(double x, double height) {
    const TerrainVertex& last = vertices.back();
    if (last.x != x || last.h != height) vertices.push_back({x, height});
  }

  void add(Kind kind, double x0) {
    const double x1 = x0 + s.segment;
    switch (kind) {
      case Kind::level:
        break;
      case Kind::step:
        corner(x0, h);
        h += draw.symmetric(s.max_height);
        corner(x0, h);
        break;
      case Kind::slope:
        corner(x0, h);
        h += s.segment * std::tan(draw.symmetric(s.max_slope));
        corner(x1, h);
        break;
      case Kind::gap: {
        const double width = s.max_gap * (0.5 + 0.5 * draw.unit());
        gaps.push_back({x0 + 0.5 * (s.segment - width), x0 + 0.5 * (s.segment + width)});
        break;
      }
      case Kind::stairs: {
        const double sign = draw.unit() < 0.5 ? 1.0 : -1.0;
        const int count = static_cast<int>(std::floor(s.segment / s.stair_run + 1e-9));
        for (int i = 0; i < count; ++i) {
          corner(x0 + i * s.stair_run, h);
          h += sign * s.stair_rise;
          corner(x0 + i * s.stair_run, h);
        }
        break;
      }
    }
  }
};

}  // namespace

GappedTerrain mixed_terrain(const MixedTerrainShape& s) {
  check_shape(s);
  std::vector<Kind> kinds{Kind::level};
  if (s.max_height > 0) kinds.push_back(Kind::step);
  if (s.max_slope > 0) kinds.push_back(Kind::slope);
  if (s.max_gap > 0) kinds.push_back(Kind::gap);
  if (s.stair_rise > 0) kinds.push_back(Kind::stairs);
  Builder b{s, Draw(s.seed), {{0.0, 0.0}}, {}, 0.0};
  for (long i = 1; static_cast<double>(i) * s.segment < s.length; ++i)
    b.add(kinds[b.draw.index(kinds.size())], static_cast<double>(i) * s.segment);
  auto ground = std::make_shared<PolylineTerrain>(std::move(b.vertices));
  return GappedTerrain(std::move(ground), std::move(b.gaps))
      .made_by({{"kind", "mixed"},
                {"seed", s.seed},
                {"length", s.length},
                {"segment", s.segment},
                {"max_height", s.max_height},
                {"max_slope", s.max_slope},
                {"max_gap", s.max_gap},
                {"stair_rise", s.stair_rise},
                {"stair_run", s.stair_run}});
}

}  // namespace hoplab
