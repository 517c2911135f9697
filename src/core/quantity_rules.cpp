#include "hoplab/core/quantity_rules.hpp"

#include <cmath>

namespace hoplab::rules {

const Rule& angle_of_attack() {
  static const Rule rule = Rule::open(-M_PI / 2, M_PI / 2, "-pi/2", "pi/2");
  return rule;
}

const Rule& gravity() {
  static const Rule rule = Rule::open_closed(0, kMaxGravity);
  return rule;
}

const Rule& mass() {
  static const Rule rule = Rule::positive();
  return rule;
}

const Rule& length() {
  static const Rule rule = Rule::positive();
  return rule;
}

const Rule& stiffness() {
  static const Rule rule = Rule::positive();
  return rule;
}

const Rule& tolerance() {
  static const Rule rule = Rule::open(1e-15, 0.01);
  return rule;
}

}  // namespace hoplab::rules
