#include "hoplab/leg/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "hoplab/leg/kinematics.hpp"
#include "leg_test_support.hpp"

namespace hoplab {
namespace {

using test::derivative;

constexpr double kG = 9.81;

// Lagrangian of the independent body points: T = 1/2 qd^T M_ref qd, V = g sum m_i y_i.
double reference_kinetic(const LegParams& p, const Vec4& q, const Vec4& qd) {
  return 0.5 * qd.dot(test::reference_mass_matrix(p, q) * qd);
}
double reference_potential(const LegParams& p, const Vec4& q) {
  const test::BodyPoints b = test::body_points(p, q);
  return kG * (p.body_mass * b.point[0].y() + p.thigh.mass * b.point[1].y() +
               p.shank.mass * b.point[3].y());
}

TEST(LegDynamics, MassMatrixSymmetricPositiveDefinite) {
  test::Random random(10);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 50; ++trial) {
      Vec4 q = random.posture();
      if (trial == 0) q[3] = 0;  // stretched
      const Mat4 M = mass_matrix(p, q);
      EXPECT_EQ((M - M.transpose()).norm(), 0.0);
      const Eigen::SelfAdjointEigenSolver<Mat4> eig(M);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    }
}

TEST(LegDynamics, MassMatrixMatchesLagrangianOfBodyPoints) {
  test::Random random(11);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 10; ++trial) {
      const Vec4 q = random.posture();
      EXPECT_LT((mass_matrix(p, q) - test::reference_mass_matrix(p, q)).norm(), 1e-10);
    }
}

TEST(LegDynamics, CoriolisAndGravityMatchLagrangeEquations) {
  // b = d/dt(dT/dqd) - dT/dq without the M qdd part = (dM/dt) qd - dT/dq; g = dV/dq.
  test::Random random(12);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 10; ++trial) {
      const Vec4 q = random.posture(), qd = random.velocity();
      const Vec4 Mdot_qd = derivative(
          [&](double s) {
            return (test::reference_mass_matrix(p, (q + s * qd).eval()) * qd).eval();
          },
          1e-3 / qd.norm());
      Vec4 dT_dq, dV_dq;
      for (int i = 0; i < 4; ++i) {
        dT_dq[i] = derivative([&](double s) {
          return Eigen::Matrix<double, 1, 1>(reference_kinetic(p, q + s * test::unit(i), qd));
        })(0);
        dV_dq[i] = derivative([&](double s) {
          return Eigen::Matrix<double, 1, 1>(reference_potential(p, q + s * test::unit(i)));
        })(0);
      }
      const Vec4 b_reference = Mdot_qd - dT_dq;
      EXPECT_LT((coriolis_centrifugal(p, q, qd) - b_reference).norm(),
                1e-8 * (1 + b_reference.norm()))
          << b_reference.transpose();
      EXPECT_LT((gravity_vector(p, q, kG) - dV_dq).norm(), 1e-9);
      EXPECT_NEAR(potential_energy(p, q, kG), reference_potential(p, q), 1e-13);
      EXPECT_NEAR(kinetic_energy(p, q, qd), reference_kinetic(p, q, qd),
                  1e-10 * kinetic_energy(p, q, qd));
    }
}

TEST(LegDynamics, CoriolisMatrixGivesBAndSkewSymmetry) {
  test::Random random(13);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec4 q = random.posture(), qd = random.velocity();
      const Mat4 C = coriolis_matrix(p, q, qd);
      const Vec4 b = coriolis_centrifugal(p, q, qd);
      EXPECT_LT((C * qd - b).norm(), 1e-12 * (1 + b.norm()));
      const Mat4 Mdot = derivative([&](double s) { return mass_matrix(p, (q + s * qd).eval()); },
                                   1e-3 / qd.norm());
      const Mat4 N = Mdot - 2 * C;
      EXPECT_LT((N + N.transpose()).norm(), 1e-9 * (1 + N.norm())) << N;
    }
}

TEST(LegDynamics, FlightCogFallsFreelyAndStanceObeysNewton) {
  // Flight: no external force but gravity, so the CoG accelerates at (0, -g) whatever the
  // torques. Stance: m r_CoG'' = ground reaction + m g_vec, and the foot does not accelerate.
  test::Random random(14);
  for (const LegParams& p : {LegParams{}, test::uneven_leg()})
    for (int trial = 0; trial < 20; ++trial) {
      const Vec4 q = random.posture(), qd = random.velocity();
      const Vec2 tau(random.uniform(-20, 20), random.uniform(-20, 20));
      const Vec4 qdd_flight = flight_dynamics(p, q, qd, tau, kG);
      const Vec2 cog_flight = cog_jacobian(p, q) * qdd_flight + cog_jacobian_dot_qd(p, q, qd);
      EXPECT_LT((cog_flight - Vec2(0, -kG)).norm(), 1e-10);

      const StanceAcceleration stance = stance_dynamics(p, q, qd, tau, kG);
      const double m = p.total_mass();
      const Vec2 cog_stance = cog_jacobian(p, q) * stance.qdd + cog_jacobian_dot_qd(p, q, qd);
      EXPECT_LT((m * cog_stance - stance.ground_reaction - m * Vec2(0, -kG)).norm(),
                1e-9 * (1 + stance.ground_reaction.norm()));
      const Vec2 foot = support_jacobian(p, q) * stance.qdd + support_jacobian_dot_qd(p, q, qd);
      EXPECT_LT(foot.norm(), 1e-9 * (1 + qd.squaredNorm()));
      // Eq. 2 residual with F_s = -ground reaction.
      const Vec4 residual = mass_matrix(p, q) * stance.qdd + coriolis_centrifugal(p, q, qd) +
                            gravity_vector(p, q, kG) -
                            support_jacobian(p, q).transpose() * stance.ground_reaction -
                            selection_matrix().transpose() * tau;
      EXPECT_LT(residual.norm(), 1e-9 * (1 + stance.ground_reaction.norm()));
    }
}

TEST(LegDynamics, SupportNullspaceProperties) {
  test::Random random(15);
  const LegParams p = test::uneven_leg();
  for (int trial = 0; trial < 10; ++trial) {
    const Vec4 q = random.posture();
    const SupportTerms s = support_terms(p, q);
    EXPECT_LT((s.J_s * s.N_s).norm(), 1e-12);          // N_s removes foot motion
    EXPECT_LT((s.N_s * s.N_s - s.N_s).norm(), 1e-12);  // a projector
    // Dynamically consistent: M^-1 N_s^T = N_s M^-1.
    EXPECT_LT((s.M_inv * s.N_s.transpose() - s.N_s * s.M_inv).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace hoplab
