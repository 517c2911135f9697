#include "hoplab/leg/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "leg_test_support.hpp"

namespace hoplab {
namespace {

using test::body_points;
using test::derivative;

TEST(LegKinematics, PositionsMatchIndependentGeometry) {
  test::Random random(1);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec4 q = random.posture();
      const test::BodyPoints b = body_points(p, q);
      EXPECT_LT((knee_position(p, q) - b.point[2]).norm(), 1e-14);
      EXPECT_LT((foot_position(p, q) - b.point[4]).norm(), 1e-14);
      EXPECT_LT((cog_position(p, q) - test::reference_cog(p, q)).norm(), 1e-14);
    }
}

// cog_motion is the simulation's one-pass read of both: the same values bit for bit, and the
// velocity a finite difference of the position along qd.
TEST(LegKinematics, CogMotionIsThePositionAndTheJacobianTimesTheRates) {
  test::Random random(4);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec4 q = random.posture(), qd = random.velocity();
      const CogMotion m = cog_motion(p, q, qd);
      EXPECT_EQ(m.position, cog_position(p, q));
      EXPECT_EQ(m.velocity, Vec2(cog_jacobian(p, q) * qd));
      const double h = 1e-4 / qd.norm();
      const Vec2 fd = (cog_position(p, q + h * qd) - cog_position(p, q - h * qd)) / (2 * h);
      EXPECT_LT((m.velocity - fd).norm(), 1e-6 * qd.norm());
    }
}

TEST(LegKinematics, SignConventions) {
  const LegParams p;
  // phi_hip > 0 puts the knee ahead of the hip; the stretched leg hangs L1 + L2 below it.
  EXPECT_GT(knee_position(p, Vec4(0, 0, 0.3, 0)).x(), 0);
  EXPECT_NEAR(foot_position(p, Vec4::Zero()).y(), -0.4, 1e-15);
  EXPECT_NEAR(inner_knee_angle(Vec4(0, 0, 0, 0)), M_PI, 1e-15);
  EXPECT_NEAR(inner_knee_angle(Vec4(0, 0, 0, -M_PI / 3)), 2 * M_PI / 3, 1e-15);
  // Forward knee (phi_knee < 0, thigh ahead): the knee lies ahead of the hip-foot line.
  const Vec4 forward(0, 0, 0.5, -1.0);
  const Vec2 hip_foot = foot_position(p, forward), hip_knee = knee_position(p, forward);
  EXPECT_GT(hip_foot.x() * hip_knee.y() - hip_foot.y() * hip_knee.x(), 0);  // knee CCW of line
}

TEST(LegKinematics, JacobiansMatchFiniteDifferences) {
  test::Random random(2);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec4 q = random.posture();
      const Mat24 J_cog_fd =
          test::jacobian_fd([&](const Vec4& x) { return cog_position(p, x); }, q);
      const Mat24 J_s_fd = test::jacobian_fd([&](const Vec4& x) { return foot_position(p, x); }, q);
      EXPECT_LT((cog_jacobian(p, q) - J_cog_fd).norm(), 1e-11);
      EXPECT_LT((support_jacobian(p, q) - J_s_fd).norm(), 1e-11);
    }
}

TEST(LegKinematics, JacobianRatesMatchFiniteDifferences) {
  test::Random random(3);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec4 q = random.posture(), qd = random.velocity();
      // dJ/dt qd along the motion q(s) = q + s qd, with a step of 1e-3 rad in the joints.
      const double h = 1e-3 / qd.norm();
      const Vec2 cog_fd = derivative(
          [&](double s) { return (cog_jacobian(p, (q + s * qd).eval()) * qd).eval(); }, h);
      const Vec2 foot_fd = derivative(
          [&](double s) { return (support_jacobian(p, (q + s * qd).eval()) * qd).eval(); }, h);
      const double scale = 1 + qd.squaredNorm();
      EXPECT_LT((cog_jacobian_dot_qd(p, q, qd) - cog_fd).norm(), 1e-10 * scale);
      EXPECT_LT((support_jacobian_dot_qd(p, q, qd) - foot_fd).norm(), 1e-10 * scale);
    }
}

}  // namespace
}  // namespace hoplab
