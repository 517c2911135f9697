#include "hoplab/leg/impact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "leg_test_support.hpp"

namespace hoplab {
namespace {

const double kAlpha = 17.8 * M_PI / 180;  // Fig. 2

LegParams scaled_segments(double scale) {
  LegParams p;
  p.thigh.mass *= scale;
  p.thigh.inertia *= scale;
  p.shank.mass *= scale;
  p.shank.inertia *= scale;
  return p;
}

TEST(LegImpact, MapTendsToIdentityForMasslessSegments) {
  double previous = INFINITY;
  for (double scale : {1e-1, 1e-2, 1e-4, 1e-6}) {
    for (Knee knee : {Knee::forward, Knee::backward}) {
      LegParams p = scaled_segments(scale);
      p.knee = knee;
      const double deviation = (cog_impact_map(p, kAlpha, 0.3) - Mat2::Identity()).norm();
      EXPECT_LT(deviation, 2 * scale) << "scale " << scale;  // the segments' share of the mass
      if (knee == Knee::forward) {
        EXPECT_LT(deviation, previous);
        previous = deviation;
      }
    }
  }
  EXPECT_LT(previous, 1e-5);
}

TEST(LegImpact, FootStopsAndTheImpulseExplainsTheVelocityJump) {
  test::Random random(40);
  for (LegParams p : {LegParams{}, test::uneven_leg()}) {
    const LegLengthRange range = leg_length_range(p);
    for (int trial = 0; trial < 20; ++trial) {
      p.knee = trial % 2 ? Knee::forward : Knee::backward;
      const double alpha = random.uniform(-0.6, 0.6);
      const double l = random.uniform(range.l_min + 0.05, range.l_max);
      const double vx = random.uniform(-3, 3), vy = random.uniform(-4, -0.5);
      const ImpactLoss r = impact_loss(p, alpha, l, vx, vy);
      EXPECT_LT((support_jacobian(p, r.q) * r.qd_plus).norm(), 1e-12);
      const Vec4 qd_minus(vx, vy, 0, 0);
      // Momentum balance of the impulsive eq. 2: M (qd+ - qd-) = J_s^T P (P on the foot).
      EXPECT_LT((mass_matrix(p, r.q) * (r.qd_plus - qd_minus) -
                 support_jacobian(p, r.q).transpose() * r.impulse)
                    .norm(),
                1e-10 * (1 + r.impulse.norm()));
      // The CoG changes momentum by the impulse: m (v+ - v-) = P.
      EXPECT_LT((p.total_mass() * (r.v_plus - Vec2(vx, vy)) - r.impulse).norm(),
                1e-10 * (1 + r.impulse.norm()));
      EXPECT_LT((r.v_plus - cog_impact_map(p, alpha, l) * Vec2(vx, vy)).norm(), 1e-13);
      // The eq. 5 function gives the same joint velocities.
      EXPECT_LT((impact_velocity(p, r.q, qd_minus) - r.qd_plus).norm(), 1e-13);
    }
  }
}

TEST(LegImpact, LossIsNonNegativeAndEq17QuadraticFormAgrees) {
  test::Random random(41);
  for (LegParams p : {LegParams{}, test::uneven_leg()}) {
    const LegLengthRange range = leg_length_range(p);
    for (int trial = 0; trial < 40; ++trial) {
      p.knee = trial % 2 ? Knee::forward : Knee::backward;
      const double alpha = random.uniform(-0.8, 0.8);
      const double l = random.uniform(range.l_min, range.l_max);
      const double vx = random.uniform(-4, 4), vy = random.uniform(-4, 4);
      const ImpactLoss r = impact_loss(p, alpha, l, vx, vy);
      const double m = p.total_mass();
      const double kinetic = 0.5 * m * (vx * vx + vy * vy);
      EXPECT_GE(r.dE, -1e-12 * kinetic);
      EXPECT_GE(r.dissipated, -1e-12 * kinetic);
      EXPECT_LE(r.dissipated, r.dE + 1e-12 * kinetic);
      EXPECT_NEAR(r.fraction, r.dE / kinetic, 1e-15);
      // Eq. 17 as printed: 0.5 m qd-^T (J^T J - N_s^T J^T J N_s) qd-.
      const Mat24 J = cog_jacobian(p, r.q);
      const Mat4 N_s = support_terms(p, r.q).N_s;
      const Vec4 qd(vx, vy, 0, 0);
      const double eq17 =
          0.5 * m * qd.dot((J.transpose() * J - N_s.transpose() * J.transpose() * J * N_s) * qd);
      EXPECT_NEAR(r.dE, eq17, 1e-12 * kinetic);
    }
  }
}

TEST(LegImpact, LossGrowsAsTheKneeExtends) {
  // Sec. II.G: the loss increases drastically as the knee extends towards stretched. At the
  // Fig. 2 touchdown velocity (apex 0.5 m at 2.5 m/s, fall to l0 cos(alpha) with l0 = 0.3 m),
  // from an inner knee angle of about 90 deg (l = 0.27 m) to the stretched leg. (Deeply folded
  // knees, below about 80 deg, lose more again; the claim is about extension.)
  const double vy = -std::sqrt(2 * 9.81 * (0.5 - 0.3 * std::cos(kAlpha)));
  for (Knee knee : {Knee::forward, Knee::backward}) {
    LegParams p;
    p.knee = knee;
    const double l_max = leg_length_range(p).l_max;
    double previous_fraction = 0, previous_knee = 0, fraction_at_l0 = 0;
    for (int i = 0; i <= 12; ++i) {
      const double l = 0.27 + (l_max - 0.27) * i / 12.0;
      const ImpactLoss r = impact_loss(p, kAlpha, l, 2.5, vy);
      const double inner_knee = inner_knee_angle(r.q);
      EXPECT_GT(inner_knee, previous_knee);
      EXPECT_GT(r.fraction, previous_fraction) << "l = " << l << ", " << knee_name(knee);
      previous_fraction = r.fraction;
      previous_knee = inner_knee;
      if (i == 0) fraction_at_l0 = impact_loss(p, kAlpha, 0.3, 2.5, vy).fraction;
    }
    EXPECT_NEAR(previous_knee, M_PI, 1e-7);
    EXPECT_GT(previous_fraction, 2 * fraction_at_l0) << knee_name(knee);
  }
}

TEST(LegImpact, BadInputIsAClearError) {
  const LegParams p;
  EXPECT_THROW(impact_loss(p, kAlpha, 0.3, std::nan(""), -2), InputError);
  try {
    cog_impact_map(p, kAlpha, 0.45);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("l must be"), std::string::npos);
  }
}

}  // namespace
}  // namespace hoplab
