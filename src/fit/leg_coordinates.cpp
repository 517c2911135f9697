// The leg's fit coordinates (leg_fit.hpp): masses, lengths, CoM fractions and inertia ratios,
// in which the physical bounds of a segment are a box.
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/fit/leg_fit.hpp"

namespace hoplab {
namespace {

// The largest inertia about its CoM a segment of this mass, length and CoM can have: its mass
// split between the two ends, m (L - c) / L at 0 and m c / L at L, gives m c (L - c).
double inertia_cap(const Segment& s) {
  return s.mass * s.com * (s.length - s.com);
}

double inertia_ratio(const Segment& s) {
  const double cap = inertia_cap(s);
  return cap > 0 ? s.inertia / cap : 0.0;
}

struct Named {
  Segment* segment;
  std::string field;  // "mass", "length", "com_fraction", "inertia_ratio"
};

Named find(LegParams& leg, const std::string& name) {
  for (const LegCoordinate& c : leg_coordinates()) {
    if (c.name != name) continue;
    const std::size_t dot = name.find('.');
    Segment* s = name.compare(0, dot, "thigh") == 0 ? &leg.thigh : &leg.shank;
    return {s, name.substr(dot + 1)};
  }
  std::string names;
  for (const LegCoordinate& c : leg_coordinates()) names += (names.empty() ? "" : ", ") + c.name;
  throw InputError("free", "names of leg coordinates (" + names + ")", "\"" + name + "\"");
}

}  // namespace

const std::vector<LegCoordinate>& leg_coordinates() {
  static const std::vector<LegCoordinate> coordinates = {
      // Masses: a thigh carries the knee's drive (belt, pulleys, bearings), at least 0.3 kg; a
      // shank is a tube with the knee's bearing and a foot, at least 0.15 kg (a 25 mm aluminium
      // tube of 1.5 mm wall weighs 0.07 kg over 0.23 m). Inertias: at most 0.8 of the two-end
      // maximum m c (L - c), some mass lying between the ends (a uniform rod is 1/3).
      {"thigh.mass", "kg", 0.3, 2.0, "thigh mass (the main body takes the rest)"},
      {"shank.mass", "kg", 0.15, 2.0, "shank mass (the main body takes the rest)"},
      {"thigh.length", "m", 0.15, 0.30, "hip to knee"},
      {"shank.length", "m", 0.15, 0.30, "knee to foot"},
      {"thigh.com_fraction", "", 0.05, 0.95, "thigh CoM from the hip / thigh length"},
      {"shank.com_fraction", "", 0.05, 0.95, "shank CoM from the knee / shank length"},
      {"thigh.inertia_ratio", "", 0.05, 0.8,
       "thigh inertia / (mass com (length - com)); 1/3 a uniform rod"},
      {"shank.inertia_ratio", "", 0.05, 0.8,
       "shank inertia / (mass com (length - com)); 1/3 a uniform rod"},
  };
  return coordinates;
}

double leg_coordinate(const LegParams& leg, const std::string& name) {
  LegParams copy = leg;
  const Named n = find(copy, name);
  const Segment& s = *n.segment;
  if (n.field == "mass") return s.mass;
  if (n.field == "length") return s.length;
  if (n.field == "com_fraction") return s.com / s.length;
  return inertia_ratio(s);
}

LegParams with_leg_coordinate(LegParams leg, const std::string& name, double value) {
  const double total = leg.total_mass();
  const Named n = find(leg, name);
  Segment& s = *n.segment;
  const double fraction = s.com / s.length, ratio = inertia_ratio(s);
  if (n.field == "mass") {
    s.mass = value;
    leg.body_mass = total - leg.thigh.mass - leg.shank.mass;
  } else if (n.field == "length") {
    s.length = value;
    s.com = fraction * value;
  } else if (n.field == "com_fraction") {
    s.com = value * s.length;
  }
  s.inertia = (n.field == "inertia_ratio" ? value : ratio) * inertia_cap(s);
  return leg;
}

}  // namespace hoplab
