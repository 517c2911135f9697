// The Model/Data split: a model is const parameters that any number of threads share; each
// thread steps in a workspace of its own (StepModel::make_data). Two data of one model on two
// threads give, bit for bit, what one data gives on one thread, for SLIPic on both stance
// integrators (CVODE's memory lives in the data) and for the ODE leg (its world does).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/sim/legsim_step_model.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

// n steps from `start` at alpha in one data: each step from the apex the last one reached.
std::vector<Apex> iterate(const StepModel& model, StepData& data, Apex start, double alpha, int n) {
  std::vector<Apex> apexes;
  StepCommand command;
  command.alpha = alpha;
  for (int i = 0; i < n; ++i) {
    const StepResult s = model.step(data, start, command, FlatTerrain(0));
    if (!s.ok) break;
    apexes.push_back(s.apex);
    start = s.apex;
  }
  return apexes;
}

void expect_same(const std::vector<Apex>& a, const std::vector<Apex>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << i;
    EXPECT_EQ(a[i].y, b[i].y) << i;
    EXPECT_EQ(a[i].vx, b[i].vx) << i;
  }
}

// The iteration on one thread, then twice at once on two threads with a data each.
void expect_two_threads_like_one(const StepModel& model, const Apex& start, double alpha, int n) {
  const std::vector<Apex> alone = iterate(model, *model.make_data(), start, alpha, n);
  ASSERT_EQ(alone.size(), static_cast<std::size_t>(n)) << model.name();
  std::vector<Apex> first, second;
  std::thread a([&] { first = iterate(model, *model.make_data(), start, alpha, n); });
  std::thread b([&] { second = iterate(model, *model.make_data(), start, alpha, n); });
  a.join();
  b.join();
  expect_same(first, alone);
  expect_same(second, alone);
}

TEST(ModelData, TwoDataOfOneSlipicOnTwoThreadsStepAsOne) {
  for (StanceIntegratorKind kind : {StanceIntegratorKind::odeint, StanceIntegratorKind::cvode}) {
    SlipicParams params;
    params.stance.integrator = kind;
    const HybridModel model = slipic_model(params);
    expect_two_threads_like_one(model, {0, 0.5, 2.5}, 18 * deg, 20);
  }
}

TEST(ModelData, TwoDataOfOneOdeLegOnTwoThreadsStepAsOne) {
  // The continuous map: each step goes on from the leg as the data's last step left it.
  const LegSimStepModel model{LegSimParams{}};
  ASSERT_TRUE(model.thread_safe());
  expect_two_threads_like_one(model, {0, 0.5, 2.5}, 18.5 * deg, 3);
}

TEST(ModelData, FixedPointsOnTwoThreadsAreThoseOfOne) {
  const HybridModel model = slip_model();
  StepCommand command;
  command.alpha = 24.3 * deg;
  auto scan = [&] {
    return fixed_points(model, *model.make_data(), command, 43.4, 0.3, 0.8, 40, FlatTerrain(0));
  };
  const std::vector<FixedPoint> alone = scan();
  ASSERT_FALSE(alone.empty());
  std::vector<FixedPoint> first, second;
  std::thread a([&] { first = scan(); });
  std::thread b([&] { second = scan(); });
  a.join();
  b.join();
  for (const auto* other : {&first, &second}) {
    ASSERT_EQ(other->size(), alone.size());
    for (std::size_t i = 0; i < alone.size(); ++i) {
      EXPECT_EQ((*other)[i].y, alone[i].y);
      EXPECT_EQ((*other)[i].slope, alone[i].slope);
    }
  }
}

TEST(ModelData, AModelRefusesTheDataOfAnotherKind) {
  const HybridModel slip = slip_model();
  const LegSimStepModel leg{LegSimParams{}};
  StepCommand command;
  command.alpha = 0.3;
  EXPECT_THROW(slip.step(*leg.make_data(), {0, 0.5, 2.5}, command, FlatTerrain(0)),
               std::invalid_argument);
  EXPECT_THROW(leg.step(*slip.make_data(), {0, 0.5, 2.5}, command, FlatTerrain(0)),
               std::invalid_argument);
  SlipParams cvode;
  cvode.stance.integrator = StanceIntegratorKind::cvode;
  try {
    slip_model(cvode).step(*slip.make_data(), {0, 0.5, 2.5}, command, FlatTerrain(0));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "slip: step data made for another stance integrator");
  }
}

}  // namespace
}  // namespace hoplab
