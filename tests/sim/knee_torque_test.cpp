// Knee torque against deflection (paper Fig. 5): the curve analysis on known loops, and the
// simulated leg at the three energy levels of Fig. 5a and with the rectified spring (Fig. 5b).
#include "hoplab/sim/knee_torque.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hoplab/core/errors.hpp"
#include "hoplab/sim/leg_sim.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

Trace loop_trace(double width) {
  // Loading tau = 50 d + width, unloading tau = 50 d - width, over d in [0, -0.5] and back.
  Trace t({"hop", "phase", "knee_deflection", "tau_knee"});
  for (int i = 0; i <= 100; ++i) t.push({1, 1, -0.005 * i, 50 * -0.005 * i - width});
  for (int i = 99; i >= 0; --i) t.push({1, 1, -0.005 * i, 50 * -0.005 * i + width});
  return t;
}

TEST(KneeTorqueCurve, MeasuresAKnownLoopAndLine) {
  const KneeTorqueCurve line = knee_torque_curve(loop_trace(0), 1);
  EXPECT_NEAR(line.stored_work, 0.5 * 50 * 0.25, 1e-9);
  EXPECT_NEAR(line.enclosed_area, 0, 1e-9);
  EXPECT_NEAR(line.stiffness, 50, 1e-9);
  EXPECT_NEAR(line.r_squared, 1, 1e-12);
  const KneeTorqueCurve loop = knee_torque_curve(loop_trace(2), 1);
  // A band of height 4 N m over 0.5 rad (less the last sample interval at the turn).
  EXPECT_NEAR(loop.enclosed_area, 2 * 2 * 0.5, 0.02);
  EXPECT_NEAR(loop.hysteresis, loop.enclosed_area / loop.stored_work, 1e-12);
  EXPECT_THROW(knee_torque_curve(loop_trace(0), 2), InputError);
}

std::string input_error(const Trace& trace) {
  try {
    knee_torque_curve(trace, 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// NaN data gave r^2 = 1, and a constant deflection a stiffness of 21.33 N m/rad from rounding.
TEST(KneeTorqueCurve, RefusesNanDataAndConstantDeflection) {
  Trace nan_torque = loop_trace(0);
  Trace with_nan(nan_torque.names());
  for (std::size_t r = 0; r < nan_torque.row_count(); ++r)
    with_nan.push({1, 1, nan_torque.column(2)[r], r == 7 ? NAN : nan_torque.column(3)[r]});
  EXPECT_NE(input_error(with_nan).find("trace must be finite knee_deflection and tau_knee on the "
                                       "stance rows of hop 1, got knee_deflection"),
            std::string::npos)
      << input_error(with_nan);
  EXPECT_NE(input_error(with_nan).find("stance row 8"), std::string::npos);

  Trace constant({"hop", "phase", "knee_deflection", "tau_knee"});
  for (int i = 0; i < 50; ++i) constant.push({1, 1, -0.3, 10.0 + 0.1 * i});
  EXPECT_NE(input_error(constant).find("a stance whose knee deflection varies"), std::string::npos)
      << input_error(constant);
}

KneeTorqueCurve fig5_hop(const LegSimParams& params, double E, double y, double alpha) {
  LegSim sim(params);
  const double m = params.leg.total_mass(), g = params.g;
  const double vx = std::sqrt(2 * (E - m * g * y) / m);
  const LegSimResult r = sim.run({0, y, vx}, alpha, 1, FlatTerrain(0));
  EXPECT_TRUE(r.ok) << r.detail;
  return knee_torque_curve(r.trace, 1);
}

TEST(KneeTorqueCurve, Fig5aLevelsShowVirtuallyNoHysteresis) {
  LegSimParams params;
  params.trace_dt = 0;
  struct Level {
    double E, alpha, y;
  };
  for (const Level& level :
       {Level{50, 10 * deg, 0.7}, Level{35, 8 * deg, 0.5}, Level{25, 5 * deg, 0.4}}) {
    const KneeTorqueCurve c = fig5_hop(params, level.E, level.y, level.alpha);
    std::printf("Fig. 5a E = %g J: stored %.3g J, enclosed %.3g J, hysteresis %.3g %%\n", level.E,
                c.stored_work, c.enclosed_area, 100 * c.hysteresis);
    EXPECT_GT(c.stored_work, 1.0);
    EXPECT_LT(c.hysteresis, 0.05);
  }
}

TEST(KneeTorqueCurve, RectifiedSpringIsNearlyLinear) {
  LegSimParams params;
  params.trace_dt = 0;
  params.spring.kind = SpringKind::rectified;
  for (double E : {25.0, 30.0, 40.0}) {
    const KneeTorqueCurve c = fig5_hop(params, E, 0.45, 8 * deg);
    std::printf("Fig. 5b E = %g J: fitted knee stiffness %.4g N m/rad, R^2 %.5f\n", E, c.stiffness,
                c.r_squared);
    EXPECT_GT(c.r_squared, 0.95);
  }
}

}  // namespace
}  // namespace hoplab
