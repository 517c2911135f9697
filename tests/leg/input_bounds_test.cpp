// The leg's functions refuse inputs beyond their documented physical bounds with an InputError
// naming the parameter, instead of computing NaN (impact_loss{vx = 1e308} gave dE = -nan,
// osc_torque{g = 1e308} NaN torques, posture{alpha = 1e308} a posture for a wrapped angle).
#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/operational_space.hpp"

namespace hoplab {
namespace {

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(LegInputBounds, PostureNeedsAnAlphaBelowTheCog) {
  const LegParams p;
  for (double alpha : {1e308, M_PI / 2, -M_PI / 2, 2.0, std::nan("")}) {
    const std::string e = error_of([&] { posture_at_cog(p, alpha, 0.3, Vec2::Zero()); });
    EXPECT_TRUE(has(e, "alpha must be")) << alpha << ": " << e;
    EXPECT_TRUE(has(e, "in (-pi/2, pi/2)")) << alpha << ": " << e;
  }
  EXPECT_TRUE(has(error_of([&] { cog_impact_map(p, 1e308, 0.3); }), "alpha must be"));
  EXPECT_NO_THROW(posture_at_cog(p, 1.5, 0.3, Vec2::Zero()));
}

TEST(LegInputBounds, ImpactLossBoundsTheSpeeds) {
  const LegParams p;
  EXPECT_TRUE(has(error_of([&] { impact_loss(p, 0.3, 0.3, 1e308, -2); }),
                  "vx must be a speed within +-1000 m/s, got 1e308"));
  EXPECT_TRUE(has(error_of([&] { impact_loss(p, 0.3, 0.3, 2.5, -1001); }), "vy must be"));
  EXPECT_TRUE(has(error_of([&] { impact_loss(p, 0.3, 0.3, NAN, -2); }), "vx must be"));
  // At the bound the result is finite and the loss lies in [0, kinetic energy].
  const ImpactLoss at_bound = impact_loss(p, 0.3, 0.3, 1000, -1000);
  const double kinetic = 0.5 * p.total_mass() * 2e6;
  EXPECT_TRUE(std::isfinite(at_bound.dE));
  EXPECT_GE(at_bound.dE, 0);
  EXPECT_LE(at_bound.dE, kinetic);
}

TEST(LegInputBounds, OscTorqueBoundsGravityRatesAndForce) {
  const LegParams p;
  const Vec4 q = posture_at_cog(p, 0.3, 0.3, Vec2(0, 0.3)).q;
  const Vec4 qd(1, -1, 2, -2);
  const Vec2 F(10, 100);
  EXPECT_TRUE(has(error_of([&] { slip_control_torque(p, q, qd, F, 1e308); }),
                  "g must be in (0, 1000], got 1e308"));
  EXPECT_TRUE(has(error_of([&] { slip_control_torque(p, q, qd, F, 0); }), "g must be"));
  EXPECT_TRUE(has(error_of([&] { slip_control_torque(p, q, Vec4(0, 0, 1e308, 0), F, 9.81); }),
                  "qd[3] must be within +-1000"));
  EXPECT_TRUE(has(error_of([&] { slip_control_torque(p, q, qd, Vec2(0, 1e308), 9.81); }),
                  "F[2] must be within +-1e7 N"));
  EXPECT_TRUE(has(error_of([&] { slip_control_torque(p, Vec4(0, NAN, 0.5, -1), qd, F, 9.81); }),
                  "q[2] must be finite"));
  const Vec2 tau = slip_control_torque(p, q, Vec4::Constant(1000), Vec2(1e7, -1e7), 1000);
  EXPECT_TRUE(tau.allFinite());
}

}  // namespace
}  // namespace hoplab
