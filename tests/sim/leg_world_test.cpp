// The ODE leg against the analytic model (leg/): unforced flight against the CVODE integrator,
// and the stance operational space controller (eq. 12) against its commanded CoG acceleration.
#include "hoplab/sim/leg_world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "hoplab/leg/operational_space.hpp"
#include "support/leg_integrator.hpp"

namespace hoplab {
namespace {

constexpr double kG = 9.81;

// Largest joint-angle and body-position error of the ODE leg against CVODE after 0.3 s of
// unforced, tumbling flight at step dt.
double free_flight_error(double dt) {
  const LegParams leg;
  const Vec4 q0(0.1, 1.0, 0.4, -1.1), qd0(1.5, 2.0, 6.0, -9.0);
  LegWorld world(leg, kG);
  world.set_state(q0, qd0);
  LegIntegrator reference(leg, kG);
  reference.reset(LegPhase::flight, 0.0, q0, qd0);
  const int steps = static_cast<int>(std::lround(0.3 / dt));
  for (int i = 0; i < steps; ++i) world.step(dt, Vec2::Zero());
  reference.advance_to(steps * dt);
  const LegState s = world.state();
  return (s.q - reference.q()).cwiseAbs().maxCoeff();
}

TEST(LegWorld, UnforcedFlightMatchesTheCvodeLegIntegratorAtFirstOrder) {
  const double coarse = free_flight_error(2e-4), fine = free_flight_error(1e-4);
  EXPECT_LT(fine, 2e-3);
  const double order = std::log2(coarse / fine);
  EXPECT_GT(order, 0.8);
  EXPECT_LT(order, 1.3);
}

TEST(LegWorld, ReadsBackTheStateItWasGiven) {
  LegParams leg;
  leg.knee = Knee::backward;
  LegWorld world(leg, kG);
  const Vec4 q(0.3, 0.6, -0.2, 1.3), qd(1.0, -2.0, 4.0, -3.0);
  world.set_state(q, qd);
  const LegState s = world.state();
  EXPECT_LT((s.q - q).norm(), 1e-12);
  EXPECT_LT((s.qd - qd).norm(), 1e-12);
  EXPECT_EQ(world.joint_rates(), Vec2(s.qd.tail<2>()));
  EXPECT_LT((world.cog_position() - cog_position(leg, q)).norm(), 1e-12);
  EXPECT_LT((world.cog_velocity() - cog_jacobian(leg, q) * qd).norm(), 1e-12);
  EXPECT_LT((world.foot_position() - foot_position(leg, q)).norm(), 1e-12);
  EXPECT_NEAR(world.kinetic_energy(), kinetic_energy(leg, q, qd), 1e-12);
}

// A foot on level ground at rest, under the eq. 12 torque for a leg force F, recomputed from
// ODE's state each step for 20 steps of 1e-5 s, with the ground's contact (friction mu) each
// step: the CoG's acceleration over the last step, the ground's force, the foot's shift and
// velocity.
struct StanceRun {
  Vec2 acceleration, force, foot_shift, foot_velocity;
};

StanceRun run_stance(const Vec2& F, double mu) {
  const LegParams leg;
  const Posture posture = posture_at_cog(leg, 0.2, 0.27, Vec2(0, 0.27 * std::cos(0.2)));
  const Vec4 qd = support_terms(leg, posture.q).N_s * Vec4(2.2, -0.8, 0, 0);
  const double dt = 1e-5;
  LegWorld world(leg, kG);
  world.set_state(posture.q, qd);
  const Vec2 anchor = world.foot_position();
  Vec2 v_before = Vec2::Zero();
  for (int i = 0; i < 20; ++i) {
    const LegState s = world.state();
    v_before = world.cog_velocity();
    const GroundContact ground{Vec2(0, 1), anchor.y() - world.foot_position().y(), mu};
    world.step(dt, slip_control_torque(leg, s.q, s.qd, F, kG), {ground});
  }
  return {(world.cog_velocity() - v_before) / dt, world.foot_force(),
          world.foot_position() - anchor, world.foot_velocity()};
}

TEST(LegWorld, StanceOscGivesTheCommandedCogAccelerationAndGroundForce) {
  // The CoG accelerates at (F + m g) / m and the ground pushes with F (contact feedback). ODE
  // holds the foot at velocity level, which sees the centripetal term of eq. 3 through the
  // previous step, so the check is on the last of 20 steps; its position update turns the shank
  // about its CoM, which moves the held foot point by dt^2 w^2 d / 2 a step (1e-9 m here).
  const Vec2 F(40, 150);
  const StanceRun r = run_stance(F, 1.0);
  const double m = LegParams{}.total_mass();
  const Vec2 commanded = (F + m * Vec2(0, -kG)) / m;
  EXPECT_LT((r.acceleration - commanded).norm(), 2e-3 * commanded.norm());
  EXPECT_LT((r.force - F).norm(), 2e-3 * F.norm());
  EXPECT_LT(r.foot_shift.norm(), 1e-7);
}

TEST(LegWorld, AFootInsideTheFrictionConeSticksAndSlidesOnItsEdge) {
  // F_t / F_n = 120 / 150 = 0.8: with mu = 1 the foot sticks; with mu = 0.5 the ground's force
  // lies on the cone's edge (|F_t| = mu F_n), the foot slides the way the leg pushes it
  // (backwards: the ground's force on the foot points forward) and ODE's CoG no longer follows.
  const Vec2 F(120, 150);
  const StanceRun stick = run_stance(F, 1.0);
  EXPECT_LT((stick.force - F).norm(), 2e-3 * F.norm());
  EXPECT_LT(stick.foot_shift.norm(), 1e-7);
  const StanceRun slide = run_stance(F, 0.5);
  EXPECT_NEAR(std::abs(slide.force.x()), 0.5 * slide.force.y(), 1e-6 * slide.force.y());
  EXPECT_LT(slide.foot_velocity.x(), -1e-3);
  EXPECT_LT(std::abs(slide.foot_velocity.y()), 0.05 * std::abs(slide.foot_velocity.x()));
}

TEST(LegWorld, TheGroundNeverPulls) {
  // A leg force that pulls the CoG down towards the foot (F_y < 0) would need the ground to pull
  // the foot up: the contact gives no force and the foot leaves the ground.
  const StanceRun pull = run_stance(Vec2(0, -150), 1.0);
  EXPECT_EQ(pull.force.norm(), 0.0);
  EXPECT_GT(pull.foot_velocity.y(), 1e-3);
}

}  // namespace
}  // namespace hoplab
