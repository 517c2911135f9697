#pragma once
// SLIPic's touchdown reset (paper eq. 15-17), also for controllers of the simulated leg: the
// CoG velocity jumps through the leg's impact map C(alpha, l0-), and the spring is
// pre-compressed by the lost kinetic energy plus a commanded energy change dE, so its rest length
// becomes l0+ = l0- + dl with (linear spring, eq. 16) k dl^2 / 2 = loss + dE.
#include "hoplab/leg/params.hpp"
#include "hoplab/slip/spring.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

struct ImpactCompensation {
  Vec2 v_plus;       // CoG velocity after the impact, C(alpha, l0-) v- (eq. 15) (m/s)
  double loss;       // CoG kinetic energy lost in the impact (eq. 17) (J), >= 0
  double fraction;   // loss / (m |v-|^2 / 2); 0 when v- = 0
  double dl;         // rest-length change l0+ - l0- (m)
  double l0_stance;  // l0+ (m)
  LegSpring spring;  // stance spring: its energy at l0- is loss + dE (eq. 16)
};

// At touchdown with angle of attack alpha (rad), stance stiffness k (N/m; for the rectified law
// the stiffness at l0-, which fixes c_rot) and pre-impact CoG velocity v_minus. The rectified
// law keeps c_rot and lowers the knee's rest flexion, phi(l0+) = phi(l0-) - sqrt(2 (loss + dE) /
// c_rot) (eq. 13). InputError(...) for non-finite input, alpha outside (-pi/2, pi/2),
// k <= 0, dE < -loss, or a rectified l0+ at or beyond 2 s_seg (the knee past stretched).
ImpactCompensation impact_compensation(const SlipicParams& params, double alpha, double k,
                                       const Vec2& v_minus, double dE = 0);

}  // namespace hoplab
