#pragma once
// Independent reference computations for the leg tests: body positions written with complex
// numbers (not the library's formulas), fourth-order finite differences, random states.
#include <array>
#include <complex>
#include <functional>
#include <random>

#include "hoplab/leg/params.hpp"

namespace hoplab::test {

// A leg with all parameters distinct, to catch swapped terms that the default might hide.
inline LegParams uneven_leg() {
  LegParams p;
  p.body_mass = 2.1;
  p.thigh = {1.1, 0.27, 0.09, 0.004};
  p.shank = {0.6, 0.33, 0.21, 0.0023};
  return p;
}

// Positions of the hip, the thigh CoM, the knee, the shank CoM and the foot. A segment pointing
// down (-i) turned counter-clockwise by its absolute angle.
struct BodyPoints {
  std::array<Vec2, 5> point;  // hip, thigh CoM, knee, shank CoM, foot
};
inline BodyPoints body_points(const LegParams& p, const Vec4& q) {
  using C = std::complex<double>;
  const C down(0, -1);
  const C hip(q[0], q[1]);
  const C thigh = down * std::polar(1.0, q[2]);
  const C shank = down * std::polar(1.0, q[2] + q[3]);
  const C knee = hip + p.thigh.length * thigh;
  const std::array<C, 5> z = {hip, hip + p.thigh.com * thigh, knee, knee + p.shank.com * shank,
                              knee + p.shank.length * shank};
  BodyPoints b;
  for (int i = 0; i < 5; ++i) b.point[i] = Vec2(z[i].real(), z[i].imag());
  return b;
}
inline Vec2 reference_cog(const LegParams& p, const Vec4& q) {
  const BodyPoints b = body_points(p, q);
  return (p.body_mass * b.point[0] + p.thigh.mass * b.point[1] + p.shank.mass * b.point[3]) /
         (p.body_mass + p.thigh.mass + p.shank.mass);
}

// Fourth-order central difference of f(s) at s = 0.
template <class F>
auto derivative(F f, double h = 1e-3) {
  return ((f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h)).eval();
}
inline Vec4 unit(int i) {
  return Vec4::Unit(i);
}

// d point / dq by finite differences.
template <class F>
Eigen::Matrix<double, 2, 4> jacobian_fd(F point, const Vec4& q) {
  Eigen::Matrix<double, 2, 4> J;
  for (int i = 0; i < 4; ++i)
    J.col(i) = derivative([&](double s) { return point((q + s * unit(i)).eval()); });
  return J;
}

// Mass matrix from T = sum 1/2 m |v|^2 + 1/2 I w^2 of the independent body points.
inline Mat4 reference_mass_matrix(const LegParams& p, const Vec4& q) {
  auto point = [&p](int i) {
    return [&p, i](const Vec4& x) { return body_points(p, x).point[i]; };
  };
  const Mat24 J_hip = jacobian_fd(point(0), q), J_thigh = jacobian_fd(point(1), q),
              J_shank = jacobian_fd(point(3), q);
  const Vec4 w_thigh(0, 0, 1, 0), w_shank(0, 0, 1, 1);
  return p.body_mass * J_hip.transpose() * J_hip + p.thigh.mass * J_thigh.transpose() * J_thigh +
         p.shank.mass * J_shank.transpose() * J_shank +
         p.thigh.inertia * w_thigh * w_thigh.transpose() +
         p.shank.inertia * w_shank * w_shank.transpose();
}

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(engine_); }
  // A posture with the knee bent either way (|phi_knee| in [0.3, 2.6]).
  Vec4 posture() {
    const double flexion = uniform(0.3, 2.6);
    return Vec4(uniform(-1, 1), uniform(0.2, 1.5), uniform(-1.2, 1.2),
                uniform(0, 1) < 0.5 ? -flexion : flexion);
  }
  Vec4 velocity() { return Vec4(uniform(-3, 3), uniform(-3, 3), uniform(-8, 8), uniform(-8, 8)); }

 private:
  std::mt19937 engine_;
};

}  // namespace hoplab::test
