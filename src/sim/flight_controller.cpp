#include "hoplab/sim/flight_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "hoplab/leg/dynamics.hpp"

namespace hoplab {
namespace {

constexpr double kDifferenceStep = 1e-3;  // s, for the reference's rates and accelerations

}  // namespace

FlightController::FlightController(const LegParams& leg, double g, double bandwidth)
    : leg_(leg),
      g_(g),
      bandwidth_(bandwidth),
      range_(leg_length_range(leg)),
      longest_(range_.l_max - 0.05 * (range_.l_max - range_.l_min)) {}

Vec2 FlightController::reference(double t) const {
  const LegPolar p = swing_.at(t);
  const double phi = std::clamp(p.phi, -1.5, 1.5);  // within (-pi/2, pi/2)
  const double l = std::clamp(p.l, range_.l_min, longest_);
  return joint_angles_at(leg_, phi, l);
}

Vec2 FlightController::torque(const LegState& s, double t) const {
  const double h = kDifferenceStep;
  const Vec2 before = reference(t - h), now = reference(t), after = reference(t + h);
  const Vec2 rate = (after - before) / (2 * h), acceleration = (after - 2 * now + before) / (h * h);
  const Vec2 joint_acceleration = acceleration + 2 * bandwidth_ * (rate - s.qd.tail<2>()) +
                                  bandwidth_ * bandwidth_ * (now - s.q.tail<2>());
  const Mat4 M_inv = mass_matrix(leg_, s.q).llt().solve(Mat4::Identity());
  const Vec4 bias = coriolis_centrifugal(leg_, s.q, s.qd) + gravity_vector(leg_, s.q, g_);
  const Mat2 joint_mobility = M_inv.bottomRightCorner<2, 2>();  // S M^-1 S^T
  return joint_mobility.inverse() * (joint_acceleration + M_inv.bottomRows<2>() * bias);
}

}  // namespace hoplab
