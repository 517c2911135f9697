#pragma once
// The paper's read-outs as targets for the leg (Hutter et al. 2010, Fig. 2-5 and sec. II.G):
// each one a quantity hoplab computes for a leg (fit/leg_readouts.hpp), the value read off
// the paper, a tolerance (the read-off accuracy, or the paper's own spread) and whether the
// paper gives it as a value or as a bound. Values are SI (angles in rad).
#include <string>
#include <vector>

namespace hoplab {

enum class TargetSense {
  equal,     // the value should be `paper`
  at_least,  // the value should be >= paper
  at_most,   // the value should be <= paper
};
const char* target_sense_name(TargetSense sense);  // "=", ">=", "<="

struct LegTarget {
  std::string name;      // "fig2_alpha"
  std::string figure;    // "Fig. 2"
  std::string quantity;  // what is computed, one line
  std::string unit;      // SI unit of paper, tolerance and value ("" when dimensionless)
  double paper = 0.0;
  double tolerance = 0.0;  // > 0
  TargetSense sense = TargetSense::equal;
};

// Every target hoplab computes, with the paper's values, in figure order.
const std::vector<LegTarget>& paper_targets();
// The catalogue entry called `name`; InputError naming "targets" (with the known names) else.
const LegTarget& paper_target(const std::string& name);

// The deviation in tolerances: (value - paper) / tolerance for equal; for a bound, how far the
// value is on the wrong side of it (0 when it holds), in tolerances. NaN for a NaN value.
double target_residual(const LegTarget& target, double value);
// |residual| <= 1: within the tolerance (a bound broken by at most one tolerance).
bool target_met(double residual);

}  // namespace hoplab
