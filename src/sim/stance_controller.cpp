#include "hoplab/sim/stance_controller.hpp"

#include <algorithm>
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "hoplab/leg/operational_space.hpp"
#include "hoplab/slipic/impact_compensation.hpp"

namespace hoplab {
StanceController::StanceController(const LegSimParams& params) : params_(params) {}

StanceImpact StanceController::touchdown(const LegState& s, const Vec2& foot, double k,
                                         double extra_energy) {
  foot_ = foot;
  const LegParams& leg = params_.leg;
  const Mat24 J = cog_jacobian(leg, s.q);
  StanceImpact pc;
  pc.v_minus = J * s.qd;
  pc.v_plus = J * (support_terms(leg, s.q).N_s * s.qd);  // eq. 5 and 15
  const double m = leg.total_mass();
  pc.loss = 0.5 * m * (pc.v_minus.squaredNorm() - pc.v_plus.squaredNorm());  // eq. 17
  // A leg that lands still swinging can leave its CoG faster than before (a negative loss);
  // the pre-compression can only add energy, so it returns none then.
  const double compensated = std::max(pc.loss, 0.0);
  const Precompression spring =
      precompress(params_.spring, params_.l0, k, compensated, extra_energy);
  pc.rest = spring.l0_plus;
  pc.dl = spring.dl;
  spring_ = spring.spring;
  return pc;
}

Vec2 StanceController::torque(const LegState& s) const {
  const Vec2 r = cog_position(params_.leg, s.q) - foot_;
  const double l = r.norm();
  const Vec2 F_leg = spring_.force(l) * r / l;                           // eq. 1
  return slip_control_torque(params_.leg, s.q, s.qd, F_leg, params_.g);  // eq. 12
}

}  // namespace hoplab
