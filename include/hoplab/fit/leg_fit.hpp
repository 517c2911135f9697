#pragma once
// Fitting the leg to the paper's read-outs at once: the leg's mass distribution and segment
// lengths (within physical bounds, total mass fixed) that minimise the sum of squared residuals
// of a table of targets (fit/leg_targets.hpp), each computed for the leg by the figure's
// own computation (fit/leg_readouts.hpp), with NLopt's bounded derivative-free least
// squares (fit/least_squares.hpp).
//
// The free parameters are coordinates of the leg in which the physical bounds are a box:
//   thigh.mass, shank.mass         kg; the main body takes the rest of the total mass
//   thigh.length, shank.length     m (the CoM fraction and inertia ratio are kept)
//   thigh.com_fraction, ...        com / length
//   thigh.inertia_ratio, ...       inertia / (mass com (length - com)): 1 is the largest a
//                                  segment of that mass, length and CoM can have (its mass at
//                                  the two ends), 1/3 a uniform rod, 0 a point mass
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/core/csv.hpp"
#include "hoplab/fit/least_squares.hpp"
#include "hoplab/fit/leg_readouts.hpp"
#include "hoplab/fit/leg_targets.hpp"
#include "hoplab/leg/params.hpp"

namespace hoplab {

struct LegCoordinate {
  std::string name;                 // "thigh.mass"
  std::string unit;                 // "kg", "m", ""
  double lower = 0.0, upper = 0.0;  // the default physical bounds
  std::string doc;
};
// Every coordinate the fit can free, with its default bounds.
const std::vector<LegCoordinate>& leg_coordinates();
// The coordinate's value for the leg; InputError naming "free" for an unknown name.
double leg_coordinate(const LegParams& leg, const std::string& name);
// The leg with the coordinate set; the body mass keeps the total mass, a length change keeps
// the CoM fraction and inertia ratio, a mass or CoM change keeps the inertia ratio.
LegParams with_leg_coordinate(LegParams leg, const std::string& name, double value);

struct LegFitSpec {
  LegParams start;                 // the start; its total mass is kept
  std::vector<LegTarget> targets;  // at least one, each with its paper value and tolerance
  std::vector<std::string> free;   // coordinates, at least one
  std::map<std::string, std::pair<double, double>> bounds;  // overrides of the defaults
  ReadoutSetup setup;  // the knee of Fig. 2, 4, 5 and the scan sizes
  LeastSquaresOptions options;
};

struct LegFitRow {
  LegTarget target;
  Readout start, fitted;                        // values at the start and at the fitted leg
  double start_residual = 0.0, residual = 0.0;  // in tolerances (NaN when the value is)
  bool met = false;                             // |residual| <= 1
};

struct LegFitParameter {
  LegCoordinate coordinate;  // with the bounds used
  double start = 0.0, fitted = 0.0;
  bool at_bound = false;  // the fitted value is within 1e-3 of the bound width of a bound
};

struct LegFitResult {
  LegParams leg;  // the fitted leg (the setup's knee)
  std::vector<LegFitRow> rows;
  std::vector<LegFitParameter> parameters;
  LeastSquaresResult fit;
  double seconds = 0.0;  // wall time
};

// Throws InputError for no targets, a tolerance <= 0 or a non-finite paper value, an unknown
// or repeated coordinate, bounds outside the physical ones (masses > 0 leaving the body > 0,
// lengths in (0, 10] m, fractions in (0, 1), ratios in [0, 1]) or not containing the start,
// a start leg that is not valid, and bad options or setup; rethrows Interrupted.
LegFitResult fit_leg(const LegFitSpec& spec);

// The table as text: one line per target (paper, tolerance, start, fitted, residual, met), then
// one per free parameter (start, fitted, bounds), then the cost and evaluations. Angles in deg.
std::string leg_fit_table(const LegFitResult& result);

// One CSV row per target: target, figure, quantity, unit, sense, paper, tolerance, start,
// fitted, residual, met (1 or 0), note; values SI. The sidecar holds the fitted leg, the free
// parameters (start, fitted, bounds), the cost, the evaluations and the provenance. Atomic, as
// every output file (core/atomic_file.hpp); `metadata` (an object: the call, the user's
// parameters) goes to the sidecar's top level. std::runtime_error on an I/O failure.
void write_leg_fit_csv(const LegFitResult& result, const std::string& path,
                       const CsvProvenance& provenance,
                       const nlohmann::json& metadata = nlohmann::json::object());

}  // namespace hoplab
