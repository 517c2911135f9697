#include "hoplab/core/mixed_terrain.hpp"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {

template <>
const ParameterTable<MixedTerrainShape>& parameter_table<MixedTerrainShape>() {
  static const ParameterTable<MixedTerrainShape> table = [] {
    ParameterField<MixedTerrainShape> seed;  // a 64-bit member: the builders take double and int
    seed.name = "seed";
    seed.rule = Rule::whole(0, 9007199254740992.0);
    seed.doc = "random seed (64-bit Mersenne Twister)";
    seed.get = [](const MixedTerrainShape& s) { return static_cast<double>(s.seed); };
    seed.is_set = [](const MixedTerrainShape&) { return true; };
    seed.set = [](MixedTerrainShape& s, double v) { s.seed = static_cast<std::uint64_t>(v); };
    using S = MixedTerrainShape;
    return ParameterTable<S>{
        seed,
        required(number_field("length", &S::length, "m", Rule::open_closed(0, kMaxPosition),
                              "length of the mixed part, from x = 0")),
        number_field("segment", &S::segment, "m", Rule::positive(), "length of each segment"),
        number_field("max_height", &S::max_height, "m", Rule::closed(0, 10),
                     "a step's height: uniform in [-max_height, max_height]"),
        number_field("max_slope", &S::max_slope, "rad", Rule::nonnegative(),
                     "a slope's angle: uniform in [-max_slope, max_slope], below pi/2"),
        number_field("max_gap", &S::max_gap, "m", Rule::nonnegative(),
                     "a gap's width: uniform in [max_gap / 2, max_gap], centred in its segment; "
                     "at most segment / 2"),
        number_field("stair_rise", &S::stair_rise, "m", Rule::closed(0, 10),
                     "each stair's rise (a flight goes up or down)"),
        number_field("stair_run", &S::stair_run, "m", Rule::positive(),
                     "each stair's tread, at most segment, at least length / 1e6")};
  }();
  return table;
}

namespace {

enum class Kind { level, step, slope, gap, stairs };

// The rules between fields (the table has each field's own).
void check_shape(const MixedTerrainShape& s) {
  check_fields(parameter_table<MixedTerrainShape>(), s);
  if (!(s.length / s.segment <= 1e5))
    throw InputError("segment", "at least length / 1e5 = " + format_number(s.length / 1e5) + " m",
                     format_number(s.segment));
  if (!(s.max_slope < std::acos(0.0)))
    throw InputError("max_slope", "in [0, pi/2) (a slope no steeper than vertical)",
                     format_number(s.max_slope));
  if (!(s.max_gap <= s.segment / 2))
    throw InputError("max_gap",
                     "in [0, segment / 2 = " + format_number(s.segment / 2) +
                         "] m (a gap narrower than its segment, ground on both sides)",
                     format_number(s.max_gap));
  if (!(s.stair_run <= s.segment))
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
