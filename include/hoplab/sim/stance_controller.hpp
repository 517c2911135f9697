#pragma once
// Stance controller of the simulated leg: the SLIPic force law imposed on the CoG by the
// support-consistent operational space control of eq. 12, evaluated on the state read from ODE
// each step. At touchdown the virtual spring's rest length becomes l0+ = l0- + dl, with the
// spring energy at l0- equal to the CoG's kinetic energy lost in the impact (eq. 16-17, from the
// measured pre-impact joint velocities) plus any commanded energy.
#include "hoplab/leg/params.hpp"
#include "hoplab/sim/leg_world.hpp"
#include "hoplab/sim/sim_params.hpp"
#include "hoplab/slip/spring.hpp"

namespace hoplab {

struct StanceImpact {
  // eq. 17: 0.5 m (|J_CoG qd-|^2 - |J_CoG N_s qd-|^2) (J); negative for a leg that lands still
  // swinging fast enough to speed its CoG up (then nothing is pre-compressed for it)
  double loss = 0.0;
  double dl = 0.0;                                     // rest length change (m)
  double rest = 0.0;                                   // l0+ (m)
  Vec2 v_minus = Vec2::Zero(), v_plus = Vec2::Zero();  // CoG velocity across the impact, eq. 15
};

class StanceController {
 public:
  explicit StanceController(const LegSimParams& params);

  // Touchdown with the foot at `foot` (eq. 5 assumes it sticks): eq. 16-17 for stiffness k (N/m, at
  // rest when rectified) and `extra_energy` (J) of commanded pre-compression. The result's rest is
  // NaN when no rest length stores the energy (a rectified spring straighter than the leg).
  // Throws InputError naming "dE" when extra_energy < -loss.
  StanceImpact touchdown(const LegState& pre_impact, const Vec2& foot, double k,
                         double extra_energy);
  // The foot point the spring acts from (a sliding foot moves).
  void set_foot(const Vec2& foot) { foot_ = foot; }
  // Eq. 12 with F_leg = F(l) (CoG - foot) / l.
  Vec2 torque(const LegState& s) const;

  const LegSpring& spring() const { return spring_; }

 private:
  const LegSimParams& params_;
  LegSpring spring_ = LegSpring::linear(0, 0);
  Vec2 foot_ = Vec2::Zero();
};

}  // namespace hoplab
