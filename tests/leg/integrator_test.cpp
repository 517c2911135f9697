#include <gtest/gtest.h>

#include <stdexcept>

#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "leg_test_support.hpp"
#include "support/leg_integrator.hpp"

namespace hoplab {
namespace {

constexpr double kG = 9.81;

double energy(const LegParams& p, const Vec4& q, const Vec4& qd) {
  return kinetic_energy(p, q, qd) + potential_energy(p, q, kG);
}

TEST(LegIntegrator, UnforcedFlightKeepsEnergyAndTheCogFallsFreely) {
  const LegParams p = test::uneven_leg();
  const Vec4 q0(0, 1.0, 0.4, -1.1), qd0(1.5, 2.0, 6.0, -9.0);  // tumbling joints
  const Vec2 cog0 = cog_position(p, q0), v0 = cog_jacobian(p, q0) * qd0;
  const double E0 = energy(p, q0, qd0);
  const double scale = kinetic_energy(p, q0, qd0) + std::abs(potential_energy(p, q0, kG));
  LegIntegrator integrator(p, kG);
  integrator.reset(LegPhase::flight, 0.0, q0, qd0);
  for (int i = 1; i <= 10; ++i) {
    const double t = 0.1 * i;
    integrator.advance_to(t);
    EXPECT_DOUBLE_EQ(integrator.time(), t);
    EXPECT_LT(std::abs(energy(p, integrator.q(), integrator.qd()) - E0), 1e-8 * scale)
        << "t = " << t;
    const Vec2 ballistic = cog0 + v0 * t + 0.5 * Vec2(0, -kG) * t * t;
    EXPECT_LT((cog_position(p, integrator.q()) - ballistic).norm(), 1e-8);
  }
}

TEST(LegIntegrator, StanceWithJointSpringsKeepsEnergyAndTheFoot) {
  // Conservative joint torques tau = -K (phi - phi_rest): T + V + spring energy is constant, and
  // the foot, held by eq. 3, stays where it touched down.
  LegParams p;
  p.knee = Knee::backward;
  const Posture touchdown = posture_at_cog(p, 0.25, 0.3, Vec2(0, 0.3 * std::cos(0.25)));
  const Vec4 q0 = touchdown.q;
  const Vec4 qd0 = support_terms(p, q0).N_s * Vec4(2.0, -1.5, 0, 0);
  const Vec2 rest = q0.tail<2>();
  const double K = 60;
  auto spring_energy = [&](const Vec4& q) { return 0.5 * K * (q.tail<2>() - rest).squaredNorm(); };
  const double E0 = energy(p, q0, qd0) + spring_energy(q0);
  const Vec2 foot0 = foot_position(p, q0);
  LegIntegrator integrator(p, kG, LegIntegratorOptions{1e-11, 1e-12, true, 1000000});
  integrator.reset(LegPhase::stance, 0.0, q0, qd0, [&](double, const Vec4& q, const Vec4&) -> Vec2 {
    return -K * (q.tail<2>() - rest);
  });
  for (int i = 1; i <= 10; ++i) {
    integrator.advance_to(0.1 * i);
    const Vec4 &q = integrator.q(), &qd = integrator.qd();
    EXPECT_LT(std::abs(energy(p, q, qd) + spring_energy(q) - E0), 1e-8 * std::abs(E0));
    EXPECT_LT((foot_position(p, q) - foot0).norm(), 1e-8);
  }
  EXPECT_GT(integrator.steps(), 0);
}

TEST(LegIntegrator, TorqueLawErrorsReachTheCaller) {
  LegIntegrator integrator(LegParams{}, kG);
  integrator.reset(LegPhase::flight, 0.0, Vec4(0, 1, 0.3, -0.6), Vec4::Zero(),
                   [](double t, const Vec4&, const Vec4&) -> Vec2 {
                     if (t > 0.05) throw std::domain_error("controller gave up");
                     return Vec2::Zero();
                   });
  EXPECT_THROW(integrator.advance_to(0.2), std::domain_error);
  // The integrator can be started again afterwards.
  integrator.reset(LegPhase::flight, 0.0, Vec4(0, 1, 0.3, -0.6), Vec4::Zero());
  integrator.advance_to(0.1);
  EXPECT_NEAR(integrator.q()[1], 1 - 0.5 * kG * 0.01, 1e-9);  // rigid fall: joints stay put
}

}  // namespace
}  // namespace hoplab
