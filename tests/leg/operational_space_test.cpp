#include "hoplab/leg/operational_space.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "leg_test_support.hpp"

namespace hoplab {
namespace {

constexpr double kG = 9.81;

// qdd of the support-consistent dynamics, eq. 4, solved directly:
// M qdd = (S N_s)^T tau - N_s^T (b + g) - J_s^T Lambda_s dJ_s/dt qd.
Vec4 eq4_acceleration(const LegParams& p, const Vec4& q, const Vec4& qd, const Vec2& tau) {
  const Mat4 M = mass_matrix(p, q);
  const Mat24 J_s = support_jacobian(p, q);
  const Mat2 Lambda_s = (J_s * M.inverse() * J_s.transpose()).inverse();
  const Mat4 N_s = Mat4::Identity() - M.inverse() * J_s.transpose() * Lambda_s * J_s;
  const Vec4 rhs = (selection_matrix() * N_s).transpose() * tau -
                   N_s.transpose() * (coriolis_centrifugal(p, q, qd) + gravity_vector(p, q, kG)) -
                   J_s.transpose() * Lambda_s * support_jacobian_dot_qd(p, q, qd);
  return M.fullPivLu().solve(rhs);
}

TEST(LegOperationalSpace, SlipLawGivesCommandedCogAcceleration) {
  test::Random random(20);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 50; ++trial) {
      const Vec4 q = random.posture();
      // A stance-consistent velocity (foot at rest).
      const Vec4 qd = support_terms(p, q).N_s * random.velocity();
      const Vec2 F_leg(random.uniform(-100, 100), random.uniform(0, 300));
      const Vec2 tau = slip_control_torque(p, q, qd, F_leg, kG);
      const Vec4 qdd = eq4_acceleration(p, q, qd, tau);
      const double m = p.total_mass();
      const Vec2 commanded = (F_leg + m * Vec2(0, -kG)) / m;
      const Vec2 achieved = cog_jacobian(p, q) * qdd + cog_jacobian_dot_qd(p, q, qd);
      EXPECT_LT((achieved - commanded).norm(), 1e-9 * (1 + commanded.norm()))
          << "q = " << q.transpose();
      // The same torque in the library's stance dynamics: the ground then pushes with F_leg.
      const StanceAcceleration stance = stance_dynamics(p, q, qd, tau, kG);
      EXPECT_LT((stance.qdd - qdd).norm(), 1e-9 * (1 + qdd.norm()));
      EXPECT_LT((stance.ground_reaction - F_leg).norm(), 1e-8 * (1 + F_leg.norm()));
    }
}

TEST(LegOperationalSpace, TaskInertiaIsBodyMassForMasslessSegments) {
  // With (nearly) massless segments the CoG is a point mass moved by the leg: Lambda* = m I,
  // and mu*, p* vanish apart from the weight of the body.
  LegParams p;
  const double scale = 1e-7;
  p.thigh.mass *= scale;
  p.thigh.inertia *= scale;
  p.shank.mass *= scale;
  p.shank.inertia *= scale;
  test::Random random(21);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec4 q = random.posture();
    const Vec4 qd = support_terms(p, q).N_s * random.velocity();
    const OscTerms t = osc_terms(p, q, qd, kG);
    const double m = p.total_mass();
    EXPECT_LT((t.Lambda_star - m * Mat2::Identity()).norm(), 1e-4 * m);
    EXPECT_LT(t.mu_star.norm(), 1e-4 * m);
    EXPECT_LT((t.p_star - Vec2(0, m * kG)).norm(), 1e-4 * m * kG);
  }
}

TEST(LegOperationalSpace, SingularPostureIsAClearError) {
  const LegParams p;
  try {
    slip_control_torque(p, Vec4(0, 0.4, 0.1, 0.0), Vec4::Zero(), Vec2(0, 50), kG);
    FAIL() << "stretched knee accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("q must be"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hoplab
