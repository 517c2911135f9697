#include "hoplab/leg/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "leg_test_support.hpp"

namespace hoplab {
namespace {

TEST(LegInverseKinematics, RoundTripBothKnees) {
  test::Random random(30);
  for (LegParams p : {LegParams{}, test::uneven_leg()})
    for (Knee knee : {Knee::forward, Knee::backward}) {
      p.knee = knee;
      const LegLengthRange range = leg_length_range(p);
      for (int trial = 0; trial < 50; ++trial) {
        const double alpha = random.uniform(-1.2, 1.2);
        const double l = random.uniform(range.l_min, range.l_max);
        const Vec2 cog(random.uniform(-2, 2), random.uniform(0, 2));
        const Posture posture = posture_at_cog(p, alpha, l, cog);
        const Vec4& q = posture.q;
        // Independent forward kinematics (test geometry), not the library's.
        const Vec2 ref_cog = test::reference_cog(p, q);
        const Vec2 ref_foot = test::body_points(p, q).point[4];
        EXPECT_LT((ref_cog - cog).norm(), 1e-12);
        EXPECT_LT((ref_foot - ref_cog - l * Vec2(std::sin(alpha), -std::cos(alpha))).norm(), 1e-12);
        EXPECT_EQ(knee == Knee::forward, q[3] <= 0);
        EXPECT_DOUBLE_EQ(posture.inner_knee, M_PI - std::abs(q[3]));
        // Knee ahead of (forward) or behind (backward) the hip-foot line.
        const Vec2 hip_foot = ref_foot - q.head<2>();
        const Vec2 hip_knee = test::body_points(p, q).point[2] - q.head<2>();
        const double side = hip_foot.x() * hip_knee.y() - hip_foot.y() * hip_knee.x();
        EXPECT_EQ(knee == Knee::forward, side > 0);

        const Posture at_body = posture_at_body(p, alpha, l, Vec2(0.3, 0.7));
        EXPECT_EQ(at_body.q.head<2>(), Vec2(0.3, 0.7));
        EXPECT_EQ(at_body.q.tail<2>(), q.tail<2>());
        EXPECT_EQ(joint_angles_at(p, alpha, l), Vec2(q.tail<2>()));
      }
    }
}

TEST(LegInverseKinematics, StretchedLegAtMaximumLength) {
  const LegParams p;
  const LegLengthRange range = leg_length_range(p);
  const Posture stretched = posture_at_cog(p, 0.2, range.l_max, Vec2::Zero());
  EXPECT_NEAR(stretched.inner_knee, M_PI, 1e-7);
  // The CoG then lies on the straight leg, between hip and foot.
  EXPECT_NEAR(stretched.q[2], 0.2, 1e-7);
}

TEST(LegInverseKinematics, UnreachableLengthIsAClearError) {
  const LegParams p;
  for (double l : {0.5, -0.1, 0.0, std::nan("")}) {
    try {
      posture_at_cog(p, 0.3, l, Vec2::Zero());
      FAIL() << "l = " << l << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("l must be within ["), std::string::npos) << e.what();
    }
    EXPECT_THROW(joint_angles_at(p, 0.3, l), InputError) << l;
  }
  EXPECT_THROW(posture_at_cog(p, INFINITY, 0.3, Vec2::Zero()), InputError);
  EXPECT_THROW(joint_angles_at(p, INFINITY, 0.3), InputError);
}

}  // namespace
}  // namespace hoplab
