#include "hoplab/slipic/impact_compensation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "input_error.hpp"
#include "light_leg.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

// Post-impact CoG velocity from eq. 5 on joint velocities: qd- = [v-; 0; 0] (the body moves with
// the CoG, joints at rest), qd+ = N_s qd-, v+ = J_CoG qd+.
Vec2 post_impact_velocity(const LegParams& leg, double alpha, double l, const Vec2& v_minus) {
  const Vec4 q = posture_at_cog(leg, alpha, l, Vec2::Zero()).q;
  Vec4 qd_minus;
  qd_minus << v_minus, 0, 0;
  return cog_jacobian(leg, q) * impact_velocity(leg, q, qd_minus);
}

class KneeOfTheLeg : public ::testing::TestWithParam<Knee> {};

TEST_P(KneeOfTheLeg, VelocityMapAndPrecompressionOfTheLinearSpring) {
  SlipicParams p;
  p.leg.knee = GetParam();
  const double m = p.leg.total_mass();
  for (double alpha : {5 * deg, 17.8 * deg, 25 * deg})
    for (Vec2 v_minus : {Vec2(2.5, -2.05), Vec2(1.0, -1.5), Vec2(3.5, -0.8)})
      for (double k : {2000.0, 4000.0, 8000.0}) {
        ImpactCompensation c = impact_compensation(p, alpha, k, v_minus);
        const Vec2 v_plus = post_impact_velocity(p.leg, alpha, p.l0, v_minus);
        EXPECT_LT((c.v_plus - v_plus).norm(), 1e-12);
        EXPECT_LT((c.v_plus - cog_impact_map(p.leg, alpha, p.l0) * v_minus).norm(), 1e-12);
        const double loss = 0.5 * m * (v_minus.squaredNorm() - v_plus.squaredNorm());
        EXPECT_GT(loss, 0);
        EXPECT_NEAR(c.loss, loss, 1e-12 * loss);
        EXPECT_NEAR(c.fraction, loss / (0.5 * m * v_minus.squaredNorm()), 1e-12);
        // Eq. 16: k dl^2 / 2 = loss, l0+ = l0- + dl.
        EXPECT_NEAR(0.5 * k * c.dl * c.dl, loss, 1e-12 * loss);
        EXPECT_GT(c.dl, 0);
        EXPECT_DOUBLE_EQ(c.l0_stance, p.l0 + c.dl);
        EXPECT_DOUBLE_EQ(c.spring.rest_length(), c.l0_stance);
        EXPECT_NEAR(c.spring.force(p.l0), k * c.dl, 1e-9);
      }
}

TEST_P(KneeOfTheLeg, CommandedEnergyAddsToThePrecompression) {
  SlipicParams p;
  p.leg.knee = GetParam();
  // 0.25 m segments reach far enough to store the Fig. 4 energy step of 11.5 J.
  p.leg.thigh.length = p.leg.shank.length = 0.25;
  const Vec2 v_minus(2.5, -2.05);
  const double alpha = 17.8 * deg;
  const double loss = impact_compensation(p, alpha, p.spring.k, v_minus).loss;
  for (double dE : {11.5, 1.0, -0.5 * loss, -loss}) {
    ImpactCompensation c = impact_compensation(p, alpha, p.spring.k, v_minus, dE);
    EXPECT_NEAR(0.5 * p.spring.k * c.dl * c.dl, loss + dE, 1e-12 * (loss + std::abs(dE)));
    EXPECT_NEAR(c.spring.energy(p.l0), loss + dE, 1e-12 * (loss + std::abs(dE)));
  }
  EXPECT_NEAR(impact_compensation(p, alpha, p.spring.k, v_minus, -loss).dl, 0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Slipic, KneeOfTheLeg, ::testing::Values(Knee::forward, Knee::backward));

TEST(ImpactCompensation, RectifiedSpringTurnsTheKneeRestFlexion) {
  SlipicParams p;
  p.spring.kind = SpringKind::rectified;
  const Vec2 v_minus(2.5, -2.05);
  for (double dE : {0.0, 3.0}) {
    ImpactCompensation c = impact_compensation(p, 17.8 * deg, p.spring.k, v_minus, dE);
    // c_rot from the stiffness at l0-: k = c_rot / (s^2 sin^2(phi(l0-)/2)) (eq. 14 at rest).
    const double s = p.spring.s_seg, half_chord = p.l0 / (2 * s);
    const double c_rot = p.spring.k * s * s * (1 - half_chord * half_chord);
    const double phi_minus = 2 * std::acos(p.l0 / (2 * s)),
                 phi_plus = 2 * std::acos(c.l0_stance / (2 * s));
    EXPECT_NEAR(0.5 * c_rot * (phi_minus - phi_plus) * (phi_minus - phi_plus), c.loss + dE,
                1e-12 * (c.loss + dE));
    EXPECT_GT(c.l0_stance, p.l0);
    EXPECT_LT(c.l0_stance, 2 * s);
    // The stance spring keeps c_rot: eq. 14 force at l0- with rest length l0+.
    const double force =
        c_rot * (phi_minus - phi_plus) / (s * std::sqrt(1 - half_chord * half_chord));
    EXPECT_NEAR(c.spring.force(p.l0), force, 1e-9 * force);
  }
}

TEST(ImpactCompensation, MasslessSegmentsGiveTheIdentity) {
  SlipicParams p;
  p.leg = test::light_leg(1e-9);
  const Vec2 v_minus(2.5, -2.05);
  ImpactCompensation c = impact_compensation(p, 20 * deg, p.spring.k, v_minus);
  EXPECT_LT((c.v_plus - v_minus).norm(), 1e-8);
  EXPECT_LT(c.fraction, 1e-8);
  EXPECT_LT(c.dl, 1e-5);
}

using test::input_error_message;

TEST(ImpactCompensation, BadInput) {
  SlipicParams p;
  const Vec2 v(2.5, -2.05);
  const double loss = impact_compensation(p, 0.3, p.spring.k, v).loss;
  EXPECT_EQ(input_error_message([&] { impact_compensation(p, 0.3, p.spring.k, v, -1.01 * loss); }),
            "dE must be >= -loss (-" + format_number(loss) +
                " J: the impact loss that the pre-compression returns), got " +
                format_number(-1.01 * loss));
  EXPECT_NE(
      input_error_message([&] { impact_compensation(p, M_PI / 2, p.spring.k, v); }).find("alpha"),
      std::string::npos);
  EXPECT_NE(input_error_message([&] { impact_compensation(p, NAN, p.spring.k, v); }).find("alpha"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              impact_compensation(p, 0.3, p.spring.k, Vec2(NAN, -1));
            }).find("vx"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { impact_compensation(p, 0.3, -5, v); }).find("k must be > 0"),
            std::string::npos);
  EXPECT_NE(
      input_error_message([&] { impact_compensation(p, 0.3, p.spring.k, v, NAN); }).find("dE"),
      std::string::npos);
  // A commanded energy whose rest length comes too close to the stretched leg: the largest one that
  // fits puts l0+ exactly at the reach less the reach margin, k (reach - l0)^2 / 2 = loss +
  // dE_max (eq. 16).
  const double reach = leg_length_range(p.leg).l_max - p.reach_margin;
  const double dE_max = 0.5 * p.spring.k * (reach - p.l0) * (reach - p.l0) - loss;
  EXPECT_NEAR(impact_compensation(p, 0.3, p.spring.k, v, 0.999 * dE_max).l0_stance, reach, 1e-4);
  EXPECT_NE(input_error_message([&] {
              impact_compensation(p, 0.3, p.spring.k, v, 1.001 * dE_max);
            }).find("dE must be <= " + format_number(dE_max)),
            std::string::npos);
  // Rectified: segments of 0.152 m leave the knee 0.32 rad of flexion at l0- = 0.30 m, less
  // than the loss needs from this soft torsion spring.
  p.spring.kind = SpringKind::rectified;
  p.spring.s_seg = 0.152;
  EXPECT_NE(input_error_message([&] {
              impact_compensation(p, 0.3, p.spring.k, v);
            }).find("l0+ must be < 2 s_seg"),
            std::string::npos);
}

}  // namespace
}  // namespace hoplab
