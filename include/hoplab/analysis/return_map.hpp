#pragma once
// Step-to-step analysis of any StepModel (paper sec. II.B): the apex return map y_{i+1} = P(y_i)
// at a fixed energy level, its fixed points and their stability (slope dy_{i+1}/dy_i), the
// alpha or k that makes an apex periodic, and basins of attraction. Grids of them (sweeps,
// stability maps) are studies of the cell engine (analysis/sweep.hpp).
// Each function steps the const `model` in `data` (a workspace made by model.make_data(), used
// by one thread at a time; a continuous ODE leg goes on in it from the apex its last step
// ended at). Energy level E = m g y + m vx^2 / 2 at apex (absolute y). Bad input throws
// InputError naming "<model>:<function>"; failed steps are results.
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

// Forward apex speed at height y on energy level E; InputError when E < m g y.
// `function` names the caller in errors (default "<model>:apex_speed").
double apex_speed(const StepModel& model, double y, double E);

struct ApexMapResult {
  bool ok = false;
  double y = 0.0, vx = 0.0;  // the next apex (ok)
  Failure failure = Failure::none;
  std::string detail;
};

// P(y): next apex height from apex height y at energy E. InputError for an apex below the
// touchdown height, an energy too low for the height, or non-finite input.
ApexMapResult apex_map(const StepModel& model, StepData& data, double y, double E,
                       const StepCommand& command, const Terrain& terrain);

struct FixedPoint {
  double y = 0.0, vx = 0.0;
  double slope = 0.0;   // dy_{i+1}/dy_i (Richardson-extrapolated central differences)
  bool stable = false;  // |slope| < 1
};

// Every fixed point of P in [y_min, y_max]: n heights scanned, sign changes of P(y) - y
// refined with TOMS 748. Ascending y. y_max must not exceed E / (m g).
std::vector<FixedPoint> fixed_points(const StepModel& model, StepData& data,
                                     const StepCommand& command, double E, double y_min,
                                     double y_max, int n, const Terrain& terrain);

// Slope dP/dy at y (Richardson extrapolation of central differences); NaN when P fails nearby.
double map_slope(const StepModel& model, StepData& data, double y, double E,
                 const StepCommand& command, const Terrain& terrain);

struct PeriodicSolution {
  double value = 0.0;  // alpha (rad) or k (N/m)
  double slope = 0.0;  // dy_{i+1}/dy_i of the apex map at that value
  bool stable = false;
};

// The alphas in [alpha_min, alpha_max] for which `apex` is a fixed point (same y and vx after
// one step), ascending; `n` values are scanned before refinement. command.k is used as is.
std::vector<PeriodicSolution> periodic_alpha(const StepModel& model, StepData& data,
                                             const Apex& apex, double alpha_min, double alpha_max,
                                             const Terrain& terrain, int n = 64,
                                             const StepCommand& base = {});
// Likewise over the leg stiffness k in [k_min, k_max] (log-spaced scan) at the given alpha.
std::vector<PeriodicSolution> periodic_k(const StepModel& model, StepData& data, const Apex& apex,
                                         double alpha, double k_min, double k_max,
                                         const Terrain& terrain, int n = 64);

struct BasinInterval {
  FixedPoint fixed_point;
  double lower = 0.0, upper = 0.0;  // contiguous interval of apex heights around it
  double measure = 0.0;             // total length of scanned heights that return (grid estimate)
};

// The finest basin edge tolerance (m): apex heights resolve to about 1e-16 m in double
// precision, so a bisection to less would never end.
inline constexpr double kMinBasinTolerance = 1e-12;

// For each stable fixed point in [y_min, y_max], the apex heights whose iterates return to it
// (n heights scanned, interval edges bisected to edge_tolerance, 1e-9 m by default, at least
// kMinBasinTolerance (InputError "basin_tolerance"); an edge
// whose bracket holds exactly one unstable fixed point is taken there when the heights
// edge_tolerance / 2 either side of it return and do not). An iterate has returned when it
// stays within capture radius of the fixed point; max_iterations bounds the iteration.
std::vector<BasinInterval> basin(const StepModel& model, StepData& data, const StepCommand& command,
                                 double E, double y_min, double y_max, int n,
                                 const Terrain& terrain, int max_iterations = 1000,
                                 double edge_tolerance = 1e-9);
// The same from the fixed points that fixed_points(model, data, command, E, y_min, y_max, n,
// terrain) returned (so a caller that needs them all computes them once).
std::vector<BasinInterval> basin(const StepModel& model, StepData& data, const StepCommand& command,
                                 double E, const std::vector<FixedPoint>& all_fixed_points,
                                 double y_min, double y_max, int n, const Terrain& terrain,
                                 int max_iterations = 1000, double edge_tolerance = 1e-9);

}  // namespace hoplab
