#include "hoplab/leg/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <array>
#include <cmath>

#include "hoplab/leg/kinematics.hpp"
#include "leg_terms.hpp"

namespace hoplab {

using namespace leg_detail;

namespace {

// Rotational terms of T = 1/2 qd^T M qd in the absolute segment rates w1 = a1', w2 = a2':
// 1/2 A11 w1^2 + 1/2 A22 w2^2 + h0 cos(phi_knee) w1 w2.
struct RotationalInertia {
  double A11;  // thigh about the hip, with the shank's mass at the knee
  double A22;  // shank about the knee
  double h0;   // coupling m2 L1 c2
};
RotationalInertia rotational_inertia(const LegParams& p) {
  const Segment &t = p.thigh, &s = p.shank;
  return {t.mass * t.com * t.com + t.inertia + s.mass * t.length * t.length,
          s.mass * s.com * s.com + s.inertia, s.mass * t.length * s.com};
}

// dM/dq_k for k = phi_hip (index 0) and phi_knee (index 1); M does not depend on x, y.
std::array<Mat4, 2> mass_matrix_gradient(const LegParams& p, const Vec4& q) {
  const SegmentAngles a = segment_angles(q);
  const CogArms arms = cog_arms(p);
  const double mk1 = arms.m * arms.k1, mk2 = arms.m * arms.k2;
  const double h0 = rotational_inertia(p).h0;
  std::array<Mat4, 2> dM;
  for (Mat4& d : dM) d.setZero();
  // d/d phi_hip: both segment angles turn.
  dM[0](0, 2) = -(mk1 * a.s1 + mk2 * a.s2);
  dM[0](1, 2) = mk1 * a.c1 + mk2 * a.c2;
  dM[0](0, 3) = -mk2 * a.s2;
  dM[0](1, 3) = mk2 * a.c2;
  // d/d phi_knee: the shank angle turns, and the coupling h0 cos(phi_knee) changes.
  dM[1](0, 2) = dM[1](0, 3) = -mk2 * a.s2;
  dM[1](1, 2) = dM[1](1, 3) = mk2 * a.c2;
  dM[1](2, 2) = -2 * h0 * std::sin(q[3]);
  dM[1](2, 3) = -h0 * std::sin(q[3]);
  for (Mat4& d : dM) d.triangularView<Eigen::StrictlyLower>() = d.transpose();
  return dM;
}

}  // namespace

Mat24 selection_matrix() {
  Mat24 S = Mat24::Zero();
  S(0, 2) = S(1, 3) = 1;
  return S;
}

Mat4 mass_matrix(const LegParams& p, const Vec4& q) {
  const SegmentAngles a = segment_angles(q);
  const CogArms arms = cog_arms(p);
  const RotationalInertia r = rotational_inertia(p);
  const double mk1 = arms.m * arms.k1, mk2 = arms.m * arms.k2;
  const double coupling = r.h0 * std::cos(q[3]);
  Mat4 M;
  M(0, 0) = M(1, 1) = arms.m;
  M(0, 1) = 0;
  // Body translation against the joints: m J_CoG columns 3 and 4.
  M(0, 2) = mk1 * a.c1 + mk2 * a.c2;
  M(1, 2) = mk1 * a.s1 + mk2 * a.s2;
  M(0, 3) = mk2 * a.c2;
  M(1, 3) = mk2 * a.s2;
  // Joints, from w1 = phi_hip', w2 = phi_hip' + phi_knee'.
  M(2, 2) = r.A11 + r.A22 + 2 * coupling;
  M(2, 3) = r.A22 + coupling;
  M(3, 3) = r.A22;
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
  return M;
}

Vec4 coriolis_centrifugal(const LegParams& p, const Vec4& q, const Vec4& qd) {
  const SegmentAngles a = segment_angles(q);
  const CogArms arms = cog_arms(p);
  const double w1 = qd[2], w2 = qd[2] + qd[3];
  const double h = rotational_inertia(p).h0 * std::sin(q[3]);
  Vec4 b;
  // Body rows: m dJ_CoG/dt qd, the centripetal pull of the segment masses.
  b.head<2>() = -arms.m * (arms.k1 * w1 * w1 * direction(a.s1, a.c1) +
                           arms.k2 * w2 * w2 * direction(a.s2, a.c2));
  // Joint rows: the thigh-shank coupling of the double pendulum.
  b[2] = h * (w1 * w1 - w2 * w2);
  b[3] = h * w1 * w1;
  return b;
}

Mat4 coriolis_matrix(const LegParams& p, const Vec4& q, const Vec4& qd) {
  // C_ij = sum_k Gamma_ijk qd_k, Gamma_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2.
  const std::array<Mat4, 2> dM = mass_matrix_gradient(p, q);
  auto dM_dq = [&dM](int k, int i, int j) { return k < 2 ? 0.0 : dM[k - 2](i, j); };
  Mat4 C;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double c = 0;
      for (int k = 0; k < 4; ++k)
        c += 0.5 * (dM_dq(k, i, j) + dM_dq(j, i, k) - dM_dq(i, j, k)) * qd[k];
      C(i, j) = c;
    }
  return C;
}

Vec4 gravity_vector(const LegParams& p, const Vec4& q, double g) {
  // dV/dq = m g J_CoG^T [0; 1].
  return p.total_mass() * g * cog_jacobian(p, q).row(1).transpose();
}

double kinetic_energy(const LegParams& p, const Vec4& q, const Vec4& qd) {
  return 0.5 * qd.dot(mass_matrix(p, q) * qd);
}

double potential_energy(const LegParams& p, const Vec4& q, double g) {
  return p.total_mass() * g * cog_position(p, q).y();
}

SupportTerms support_terms(const LegParams& p, const Vec4& q) {
  SupportTerms s;
  s.M_inv = mass_matrix(p, q).llt().solve(Mat4::Identity());
  s.J_s = support_jacobian(p, q);
  s.Lambda_s = (s.J_s * s.M_inv * s.J_s.transpose()).inverse();
  s.N_s = Mat4::Identity() - s.M_inv * s.J_s.transpose() * s.Lambda_s * s.J_s;
  return s;
}

StanceAcceleration stance_dynamics(const LegParams& p, const Vec4& q, const Vec4& qd,
                                   const Vec2& tau, double g) {
  const SupportTerms s = support_terms(p, q);
  const Vec4 generalized_force = selection_matrix().transpose() * tau -
                                 coriolis_centrifugal(p, q, qd) - gravity_vector(p, q, g);
  // F_s from J_s qdd + dJ_s/dt qd = 0 (eq. 3) with qdd = M^-1 (S^T tau - b - g - J_s^T F_s).
  const Vec2 F_s =
      s.Lambda_s * (s.J_s * s.M_inv * generalized_force + support_jacobian_dot_qd(p, q, qd));
  StanceAcceleration result;
  result.qdd = s.M_inv * (generalized_force - s.J_s.transpose() * F_s);
  result.ground_reaction = -F_s;
  return result;
}

Vec4 flight_dynamics(const LegParams& p, const Vec4& q, const Vec4& qd, const Vec2& tau, double g) {
  return mass_matrix(p, q).llt().solve(selection_matrix().transpose() * tau -
                                       coriolis_centrifugal(p, q, qd) - gravity_vector(p, q, g));
}

}  // namespace hoplab
