#include "hoplab/sim/flight_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "hoplab/leg/dynamics.hpp"

namespace hoplab {

FlightController::FlightController(const LegParams& leg, double g, double bandwidth)
    : leg_(leg), g_(g), bandwidth_(bandwidth) {}

Vec2 FlightController::torque(const LegState& s) const {
  const Vec2 error = target_ - s.q.tail<2>();
  const Vec2 joint_acceleration = bandwidth_ * bandwidth_ * error - 2 * bandwidth_ * s.qd.tail<2>();
  const Mat4 M_inv = mass_matrix(leg_, s.q).llt().solve(Mat4::Identity());
  const Vec4 bias = coriolis_centrifugal(leg_, s.q, s.qd) + gravity_vector(leg_, s.q, g_);
  const Mat2 joint_mobility = M_inv.bottomRightCorner<2, 2>();  // S M^-1 S^T
  return joint_mobility.inverse() * (joint_acceleration + M_inv.bottomRows<2>() * bias);
}

}  // namespace hoplab
