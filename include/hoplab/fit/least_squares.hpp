#pragma once
// Bounded least squares without derivatives: minimise sum_i r_i(x)^2 over a box of parameters,
// where each residual r_i is a deviation divided by its tolerance. The residuals come from
// simulations and root searches (apex maps, fixed points, ODE runs), so they are noisy at the
// level of the solvers' tolerances and have no usable derivatives: the minimisation is NLopt's
// derivative-free local optimisers (Subplex by default, a Nelder-Mead variant on subspaces that
// tolerates noise; BOBYQA, COBYLA and bounded Nelder-Mead on request), on the parameters scaled
// to [0, 1] over their bounds. Deterministic: the same problem gives the same result.
#include <functional>
#include <string>
#include <vector>

namespace hoplab {

struct FitParameter {
  std::string name;
  double start = 0.0;
  double lower = 0.0, upper = 0.0;  // finite, lower < upper, start within them
};

// Residuals at the parameter values x (in the order of the parameters). A non-finite residual
// (a failed computation) counts as LeastSquaresOptions::failed_residual. The function may throw;
// the exception ends the fit and is rethrown by least_squares.
using ResidualFunction = std::function<std::vector<double>(const std::vector<double>& x)>;

enum class FitMethod { subplex, bobyqa, cobyla, nelder_mead };
const char* fit_method_name(FitMethod method);
// "subplex", "bobyqa", "cobyla", "nelder_mead"; anything else is an InputError naming "method".
FitMethod fit_method_from_name(const std::string& name);

// One evaluation, for progress reports.
struct FitEvaluation {
  int index = 0;                 // 1-based
  const std::vector<double>* x;  // the parameters
  double cost = 0.0;             // sum of squared residuals (failed ones replaced)
  double best_cost = 0.0;        // the lowest cost so far
};

struct LeastSquaresOptions {
  FitMethod method = FitMethod::subplex;
  int max_evaluations = 400;     // over all restarts, >= 1
  double x_tolerance = 1e-4;     // stop when a step moves every scaled parameter less than this
  double cost_tolerance = 1e-9;  // ... or changes the cost by less than this (absolute)
  double initial_step = 0.1;     // first simplex / trust region size, in scaled units, (0, 1]
  // After convergence the method starts again from the best point with a fresh initial step,
  // up to `restarts` times, until a start no longer lowers the cost by more than
  // cost_tolerance: a simplex that collapsed on noise gets a second look.
  int restarts = 1;
  double failed_residual = 30;  // what a non-finite residual counts as, > 0
  // Called after every evaluation on the calling thread; may throw (e.g. Interrupted).
  std::function<void(const FitEvaluation&)> on_evaluation;
};

struct LeastSquaresResult {
  std::vector<double> x;          // the best parameters found
  std::vector<double> residuals;  // there (non-finite ones as the function returned them)
  double cost = 0.0;              // sum of squares there (failed ones replaced)
  double start_cost = 0.0;        // at the start
  int evaluations = 0;
  int starts = 0;           // runs of the method (1 + restarts used)
  std::string stop_reason;  // NLopt's reason for the last run ("x tolerance reached", ...)
};

// Throws InputError for no parameters, a repeated name, bounds that are not finite or not
// ordered, a start outside its bounds, or bad options; rethrows what `residuals` or
// `on_evaluation` threw (Interrupted included). poll_interrupt() runs before every evaluation.
LeastSquaresResult least_squares(const std::vector<FitParameter>& parameters,
                                 const ResidualFunction& residuals,
                                 const LeastSquaresOptions& options = {});

}  // namespace hoplab
