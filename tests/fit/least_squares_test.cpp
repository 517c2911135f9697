// Bounded derivative-free least squares (fit/least_squares.hpp): known parameters of
// synthetic data come back from a distant start with every method, an active bound gives the
// analytic constrained optimum, noise and failed evaluations are tolerated, exceptions and
// Ctrl-C pass through, and bad input names the parameter.
#include "hoplab/fit/least_squares.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {

// Residuals of y = a exp(-b t) against data made with a = 2, b = 3 (tolerance 0.01 each).
std::vector<double> decay_residuals(const std::vector<double>& x) {
  std::vector<double> r;
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i;
    r.push_back((x[0] * std::exp(-x[1] * t) - 2 * std::exp(-3 * t)) / 0.01);
  }
  return r;
}

std::vector<FitParameter> decay_parameters() {
  return {{"a", 0.5, 0.1, 5}, {"b", 0.7, 0.1, 10}};
}

std::string message_of(const std::vector<FitParameter>& parameters,
                       const LeastSquaresOptions& options = {}) {
  try {
    least_squares(parameters, decay_residuals, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

class EveryMethod : public testing::TestWithParam<FitMethod> {};

TEST_P(EveryMethod, RecoversTheParametersThatMadeTheData) {
  LeastSquaresOptions options;
  options.method = GetParam();
  options.max_evaluations = 2000;
  options.x_tolerance = 1e-8;
  options.cost_tolerance = 1e-14;
  LeastSquaresResult fit = least_squares(decay_parameters(), decay_residuals, options);
  EXPECT_NEAR(fit.x[0], 2.0, 1e-4);
  EXPECT_NEAR(fit.x[1], 3.0, 1e-4);
  EXPECT_LT(fit.cost, 1e-6);
  EXPECT_GT(fit.start_cost, 1e3);
  EXPECT_LE(fit.evaluations, 2000);
  ASSERT_EQ(fit.residuals.size(), 11u);
}

INSTANTIATE_TEST_SUITE_P(LeastSquares, EveryMethod,
                         testing::Values(FitMethod::subplex, FitMethod::bobyqa, FitMethod::cobyla,
                                         FitMethod::nelder_mead),
                         [](const testing::TestParamInfo<FitMethod>& info) {
                           return std::string(fit_method_name(info.param));
                         });

TEST(LeastSquares, AnActiveBoundGivesTheConstrainedOptimum) {
  // r = (x - 3, y + 1): the free minimum (3, -1) lies outside [0, 2] x [0, 1]; the box's
  // closest point is (2, 0) with cost 1 + 1 = 2.
  auto residuals = [](const std::vector<double>& x) {
    return std::vector<double>{x[0] - 3, x[1] + 1};
  };
  LeastSquaresResult fit = least_squares({{"x", 1, 0, 2}, {"y", 0.5, 0, 1}}, residuals);
  EXPECT_NEAR(fit.x[0], 2, 1e-3);
  EXPECT_NEAR(fit.x[1], 0, 1e-3);
  EXPECT_NEAR(fit.cost, 2, 1e-2);
  for (double v : fit.x) EXPECT_TRUE(v >= 0 && v <= 2);
}

TEST(LeastSquares, NoiseAtTheSolversLevelStillFindsTheMinimum) {
  // Deterministic pseudo-noise of 1e-6 on every residual, like a root search's tolerance.
  auto noisy = [](const std::vector<double>& x) {
    std::vector<double> r = decay_residuals(x);
    for (std::size_t i = 0; i < r.size(); ++i)
      r[i] += 1e-6 * std::sin(1e5 * x[0] + 3e4 * x[1] + static_cast<double>(i));
    return r;
  };
  LeastSquaresResult fit = least_squares(decay_parameters(), noisy);
  EXPECT_NEAR(fit.x[0], 2.0, 1e-3);
  EXPECT_NEAR(fit.x[1], 3.0, 1e-3);
}

TEST(LeastSquares, FailedEvaluationsCountAsTheFailedResidual) {
  // The computation fails (NaN) for a > 2.5, where the start lies; the fit leaves that region
  // and finds the minimum a = 1.
  auto residuals = [](const std::vector<double>& x) {
    return std::vector<double>{x[0] > 2.5 ? NAN : (x[0] - 1) / 0.1};
  };
  LeastSquaresOptions options;
  options.initial_step = 0.3;
  LeastSquaresResult fit = least_squares({{"a", 2.8, 0, 3}}, residuals, options);
  EXPECT_NEAR(fit.start_cost, 30.0 * 30.0, 1e-9);
  EXPECT_NEAR(fit.x[0], 1, 1e-3);
}

TEST(LeastSquares, TheBestEvaluationIsTheResultAndTheBudgetHolds) {
  std::vector<double> costs;
  double best_seen = HUGE_VAL;
  LeastSquaresOptions options;
  options.max_evaluations = 25;
  options.on_evaluation = [&](const FitEvaluation& e) {
    costs.push_back(e.cost);
    EXPECT_EQ(e.index, static_cast<int>(costs.size()));
    best_seen = std::min(best_seen, e.cost);
    EXPECT_EQ(e.best_cost, best_seen);
  };
  LeastSquaresResult fit = least_squares(decay_parameters(), decay_residuals, options);
  EXPECT_EQ(fit.evaluations, 25);
  EXPECT_EQ(costs.size(), 25u);
  EXPECT_EQ(fit.cost, best_seen);
  double recomputed = 0;
  for (double r : decay_residuals(fit.x)) recomputed += r * r;
  EXPECT_DOUBLE_EQ(fit.cost, recomputed);
  EXPECT_EQ(fit.stop_reason, "evaluation limit reached");
}

TEST(LeastSquares, ARestartNeverMakesTheResultWorse) {
  LeastSquaresOptions once;
  once.restarts = 0;
  LeastSquaresOptions twice = once;
  twice.restarts = 3;
  LeastSquaresResult a = least_squares(decay_parameters(), decay_residuals, once);
  LeastSquaresResult b = least_squares(decay_parameters(), decay_residuals, twice);
  EXPECT_EQ(a.starts, 1);
  EXPECT_GE(b.starts, 2);
  EXPECT_LE(b.cost, a.cost);
}

TEST(LeastSquares, ExceptionsOfTheResidualsComeBackAsThemselves) {
  auto throws = [](const std::vector<double>&) -> std::vector<double> {
    throw InputError("k", "> 0", "-5");
  };
  try {
    least_squares(decay_parameters(), throws);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "k must be > 0, got -5");
  }
}

TEST(LeastSquares, CtrlCStopsTheFit) {
  int calls = 0;
  auto residuals = [&](const std::vector<double>& x) {
    if (++calls == 5) request_interrupt();
    return decay_residuals(x);
  };
  EXPECT_THROW(least_squares(decay_parameters(), residuals), Interrupted);
  clear_interrupt();
  EXPECT_EQ(calls, 5);
}

TEST(LeastSquares, BadInputNamesTheParameter) {
  EXPECT_EQ(message_of({}), "free must be at least one parameter, got none");
  EXPECT_EQ(message_of({{"a", 1, 0, 2}, {"a", 1, 0, 2}}),
            "free must be names without repeats, got a");
  EXPECT_EQ(message_of({{"a", 1, 2, 0}}), "a bounds must be finite with lower < upper, got {2, 0}");
  EXPECT_EQ(message_of({{"a", 1, 0, INFINITY}}),
            "a bounds must be finite with lower < upper, got {0, inf}");
  EXPECT_EQ(message_of({{"a", 3, 0, 2}}), "a must be within its bounds [0, 2] at the start, got 3");
  EXPECT_EQ(message_of({{"a", NAN, 0, 2}}),
            "a must be within its bounds [0, 2] at the start, got nan");
  LeastSquaresOptions options;
  options.max_evaluations = 0;
  EXPECT_EQ(message_of(decay_parameters(), options), "max_evaluations must be >= 1, got 0");
  options = {};
  options.initial_step = 0;
  EXPECT_EQ(message_of(decay_parameters(), options), "initial_step must be in (0, 1], got 0");
  options = {};
  options.x_tolerance = NAN;
  EXPECT_EQ(message_of(decay_parameters(), options), "x_tolerance must be in (0, 1), got nan");
  options = {};
  options.failed_residual = -1;
  EXPECT_EQ(message_of(decay_parameters(), options),
            "failed_residual must be > 0 and finite, got -1");
  options = {};
  options.method = FitMethod::bobyqa;
  EXPECT_EQ(message_of({{"a", 1, 0, 2}}, options),
            "method must be a method other than bobyqa for one free parameter, got bobyqa");
  EXPECT_EQ(fit_method_from_name("bobyqa"), FitMethod::bobyqa);
  try {
    fit_method_from_name("newton");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "method must be one of subplex, bobyqa, cobyla, nelder_mead, got \"newton\"");
  }
}

}  // namespace
}  // namespace hoplab
