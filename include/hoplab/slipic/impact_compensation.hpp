#pragma once
// SLIPic's touchdown reset (paper eq. 15-17), also for controllers of the simulated leg: the
// CoG velocity jumps through the leg's impact map C(alpha, l0-), and the spring is
// pre-compressed by the lost kinetic energy plus a commanded energy change dE, so its rest length
// becomes l0+ = l0- + dl with (linear spring, eq. 16) k dl^2 / 2 = loss + dE.
#include "hoplab/leg/params.hpp"
#include "hoplab/slip/spring.hpp"
#include "hoplab/slip/spring_law.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

// The pre-compressed stance spring of eq. 16-17.
struct Precompression {
  double stored = 0.0;   // loss + dE (J), the spring's energy at l0-
  double dl = 0.0;       // l0+ - l0- (m)
  double l0_plus = 0.0;  // the stance rest length l0+ (m); NaN when no rest length stores it
  LegSpring spring = LegSpring::linear(0, 0);  // at rest length l0+ (l0- when l0+ is NaN)
};

// The one pre-compression of SLIPic and of the simulated leg's stance controller: the law's
// stance spring with stiffness at rest k (N/m) at the touchdown length l0 (stance_spring), its
// rest length moved to l0+ so that, held at l0, it stores loss + dE (J): l0+ = l0 + sqrt(2 E / k)
// (eq. 16), or for the rectified law the rest flexion phi(l0) - sqrt(2 E / c_rot) (eq. 13), NaN
// when that flexion would be negative (the knee past stretched). Throws InputError("dE", ...)
// when loss + dE < 0.
Precompression precompress(const SpringLaw& law, double l0, double k, double loss, double dE);

struct ImpactCompensation {
  Vec2 v_plus;       // CoG velocity after the impact, C(alpha, l0-) v- (eq. 15) (m/s)
  double loss;       // CoG kinetic energy lost in the impact (eq. 17) (J), >= 0
  double fraction;   // loss / (m |v-|^2 / 2); 0 when v- = 0
  double dl;         // rest-length change l0+ - l0- (m)
  double l0_stance;  // l0+ (m)
  LegSpring spring;  // stance spring: its energy at l0- is loss + dE (eq. 16)
};

// At touchdown with angle of attack alpha (rad), stance stiffness k (N/m; for the rectified law
// the stiffness at l0-, which fixes c_rot) and pre-impact CoG velocity v_minus (precompress).
// InputError(...) for non-finite input, alpha outside (-pi/2, pi/2), k <= 0, dE < -loss, a dE > 0
// whose l0+ lies beyond the leg's reach, or a rectified l0+ at or beyond 2 s_seg (the knee past
// stretched).
ImpactCompensation impact_compensation(const SlipicParams& params, double alpha, double k,
                                       const Vec2& v_minus, double dE = 0);

}  // namespace hoplab
