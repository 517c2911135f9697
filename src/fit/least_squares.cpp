// Bounded derivative-free least squares on NLopt (least_squares.hpp).
#include "hoplab/fit/least_squares.hpp"

#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <set>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {

struct MethodName {
  FitMethod method;
  const char* name;
  nlopt::algorithm algorithm;
};

constexpr MethodName kMethods[] = {
    {FitMethod::subplex, "subplex", nlopt::LN_SBPLX},
    {FitMethod::bobyqa, "bobyqa", nlopt::LN_BOBYQA},
    {FitMethod::cobyla, "cobyla", nlopt::LN_COBYLA},
    {FitMethod::nelder_mead, "nelder_mead", nlopt::LN_NELDERMEAD},
};

nlopt::algorithm algorithm_of(FitMethod method) {
  for (const MethodName& m : kMethods)
    if (m.method == method) return m.algorithm;
  return nlopt::LN_SBPLX;
}

const char* result_text(nlopt::result result) {
  switch (result) {
    case nlopt::FTOL_REACHED:
      return "cost tolerance reached";
    case nlopt::XTOL_REACHED:
      return "x tolerance reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation limit reached";
    case nlopt::STOPVAL_REACHED:
      return "cost limit reached";
    default:
      return "converged";
  }
}

void check_parameters(const std::vector<FitParameter>& parameters) {
  if (parameters.empty()) throw InputError("free", "at least one parameter", "none");
  std::set<std::string> names;
  for (const FitParameter& p : parameters) {
    if (!names.insert(p.name).second) throw InputError("free", "names without repeats", p.name);
    if (!std::isfinite(p.lower) || !std::isfinite(p.upper) || !(p.lower < p.upper))
      throw InputError(p.name + " bounds", "finite with lower < upper",
                       "{" + format_number(p.lower) + ", " + format_number(p.upper) + "}");
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw InputError(p.name,
                       "within its bounds [" + format_number(p.lower) + ", " +
                           format_number(p.upper) + "] at the start",
                       format_number(p.start));
  }
}

void check_options(const LeastSquaresOptions& o) {
  if (o.max_evaluations < 1)
    throw InputError("max_evaluations", ">= 1", std::to_string(o.max_evaluations));
  if (!(o.x_tolerance > 0 && o.x_tolerance < 1))
    throw InputError("x_tolerance", "in (0, 1)", format_number(o.x_tolerance));
  if (!(o.cost_tolerance >= 0 && std::isfinite(o.cost_tolerance)))
    throw InputError("cost_tolerance", ">= 0 and finite", format_number(o.cost_tolerance));
  if (!(o.initial_step > 0 && o.initial_step <= 1))
    throw InputError("initial_step", "in (0, 1]", format_number(o.initial_step));
  if (o.restarts < 0) throw InputError("restarts", ">= 0", std::to_string(o.restarts));
  if (!(o.failed_residual > 0 && std::isfinite(o.failed_residual)))
    throw InputError("failed_residual", "> 0 and finite", format_number(o.failed_residual));
}

// The objective on the unit box, with the best point kept and exceptions carried past NLopt.
class Objective {
 public:
  Objective(const std::vector<FitParameter>& parameters, const ResidualFunction& residuals,
            const LeastSquaresOptions& options)
      : parameters_(parameters), residuals_(residuals), options_(options) {}

  double operator()(const std::vector<double>& u) {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      const FitParameter& p = parameters_[i];
      x[i] = std::min(p.upper, std::max(p.lower, p.lower + u[i] * (p.upper - p.lower)));
    }
    poll_interrupt();
    std::vector<double> r = residuals_(x);
    double cost = 0;
    for (double ri : r) {
      const double v = std::isfinite(ri) ? ri : options_.failed_residual;
      cost += v * v;
    }
    ++evaluations;
    if (evaluations == 1) start_cost = cost;
    if (evaluations == 1 || cost < best.cost) {
      best.x = x;
      best.residuals = r;
      best.cost = cost;
      best_u = u;
    }
    if (options_.on_evaluation) options_.on_evaluation({evaluations, &x, cost, best.cost});
    return cost;
  }

  static double call(const std::vector<double>& u, std::vector<double>& /*grad*/, void* data) {
    auto* self = static_cast<Objective*>(data);
    try {
      return (*self)(u);
    } catch (...) {
      self->error = std::current_exception();
      self->opt->force_stop();
      return HUGE_VAL;
    }
  }

  LeastSquaresResult best;
  std::vector<double> best_u;
  double start_cost = 0;
  int evaluations = 0;
  std::exception_ptr error;
  nlopt::opt* opt = nullptr;

 private:
  const std::vector<FitParameter>& parameters_;
  const ResidualFunction& residuals_;
  const LeastSquaresOptions& options_;
};

// One run of the method from u (the scaled start) with at most `budget` evaluations.
nlopt::result run_once(Objective& objective, const LeastSquaresOptions& options,
                       std::vector<double> u, int budget) {
  const unsigned n = static_cast<unsigned>(u.size());
  nlopt::opt opt(algorithm_of(options.method), n);
  objective.opt = &opt;
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(&Objective::call, &objective);
  opt.set_xtol_abs(options.x_tolerance);
  opt.set_ftol_abs(options.cost_tolerance);
  opt.set_maxeval(budget);
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i)  // a step that stays inside the box from this start
    step[i] = u[i] + options.initial_step <= 1 ? options.initial_step : -options.initial_step;
  opt.set_initial_step(step);
  double cost = 0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(u, cost);
  } catch (const nlopt::forced_stop&) {
    if (objective.error) std::rethrow_exception(objective.error);
    throw;
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::FTOL_REACHED;  // the cost cannot be lowered at this precision
  }
  if (objective.error) std::rethrow_exception(objective.error);
  return result;
}

}  // namespace

const char* fit_method_name(FitMethod method) {
  for (const MethodName& m : kMethods)
    if (m.method == method) return m.name;
  return "subplex";
}

FitMethod fit_method_from_name(const std::string& name) {
  for (const MethodName& m : kMethods)
    if (name == m.name) return m.method;
  throw InputError("method", "one of subplex, bobyqa, cobyla, nelder_mead", "\"" + name + "\"");
}

LeastSquaresResult least_squares(const std::vector<FitParameter>& parameters,
                                 const ResidualFunction& residuals,
                                 const LeastSquaresOptions& options) {
  check_parameters(parameters);
  check_options(options);
  if (options.method == FitMethod::bobyqa && parameters.size() < 2)
    throw InputError("method", "a method other than bobyqa for one free parameter", "bobyqa");
  std::vector<double> u(parameters.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const FitParameter& p = parameters[i];
    u[i] = (p.start - p.lower) / (p.upper - p.lower);
  }
  Objective objective(parameters, residuals, options);
  nlopt::result last = nlopt::FAILURE;
  int starts = 0;
  for (;;) {
    const double before = objective.evaluations ? objective.best.cost : HUGE_VAL;
    last = run_once(objective, options, objective.evaluations ? objective.best_u : u,
                    options.max_evaluations - objective.evaluations);
    ++starts;
    const bool improved = before - objective.best.cost > options.cost_tolerance;
    if (starts > options.restarts || !improved || last == nlopt::MAXEVAL_REACHED ||
        objective.evaluations >= options.max_evaluations)
      break;
  }
  LeastSquaresResult result = objective.best;
  result.start_cost = objective.start_cost;
  result.evaluations = objective.evaluations;
  result.starts = starts;
  result.stop_reason = result_text(last);
  return result;
}

}  // namespace hoplab
