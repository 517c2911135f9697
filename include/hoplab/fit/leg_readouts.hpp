#pragma once
// The paper's read-outs computed for a leg (the targets of fit/leg_targets.hpp), each by
// the computation that makes the figure, at the paper's conditions (k = 4000 N/m, l0- = 0.30 m,
// g = 9.81 m/s^2, level ground unless the figure has steps):
//   Fig. 2    SLIPic's periodic alpha from the apex 0.5 m at 2.5 m/s (the lowest of 1..60 deg)
//             and one step at it (rows every 1e-4 s): l0+, the CoG minimum, vy across the
//             impact (eq. 15), the lowest forward speed, touchdown and apex x; the inner knee
//             angle of the touchdown posture and the impact loss fraction (eq. 17).
//   Fig. 3c   the largest stable apex speed at 25, 35 and 50 J, backward knee (as the paper),
//             over alpha in [alpha_min, alpha_max] (analysis/stable_speed.hpp), apex heights
//             0.2 .. 1.0 m as in Fig. 3b.
//   Fig. 4    SLIPic planned dead-beat over the Fig. 4 steps from the apex 0.5 m at 2.5 m/s
//             for three hops, then the largest energy step (bisected to 1e-3 J in 0 .. 30 J)
//             whose fourth hop the planner can still plan and the leg can store.
//   Fig. 5a   the ODE leg under the SLIPic controller, one hop from the apex 0.7 m at 50 J,
//             alpha 10 deg, every step recorded: the peak |tau_knee| of the stance, the largest
//             flexion and extension of the knee from its touchdown angle, and the hysteresis.
//   Fig. 5b   the ODE leg with the rectified spring (eq. 13-14, s_seg the mean segment length)
//             from the apex 0.45 m at 25, 30, 40 J, alpha 8 deg: the mean fitted knee stiffness,
//             positive when the knee resists its deflection.
// Fig. 2, 4 and 5 use the setup's knee (the paper does not name it); Fig. 3c the backward knee.
#include <string>
#include <vector>

#include "hoplab/leg/params.hpp"

namespace hoplab {

struct ReadoutSetup {
  Knee knee = Knee::backward;                    // Fig. 2, 4 and 5
  double fig3c_alpha_min = -0.5235987755982988;  // rad (-30 deg)
  double fig3c_alpha_max = 0.6108652381980153;   // rad (35 deg)
  int fig3c_n_alpha = 33;                        // alpha scan, refined around its best (3 rounds)
  int fig3c_n_heights = 100;                     // apex heights per alpha
  double sim_dt = 1e-4;                          // s, ODE step of Fig. 5
};

struct Readout {
  double value = 0.0;  // NaN when the computation failed
  std::string note;    // why it failed, or a remark ("at the edge of the alpha range")
};

// The values of the named targets for `leg` (its knee is replaced by the setup's, or the
// backward knee for Fig. 3c), in the order of `names`. Each figure's computation runs once,
// when one of its targets is named. InputError for an unknown name or a bad setup; physical
// failures (no periodic alpha, a fall of the ODE leg) are NaN with a note.
std::vector<Readout> leg_readouts(const LegParams& leg, const std::vector<std::string>& names,
                                  const ReadoutSetup& setup = {});

// InputError for a setup outside its ranges (alpha in (-pi/2, pi/2), ordered; n_alpha in
// [2, 1000]; n_heights in [10, 10000]; sim_dt in (0, 1e-3]).
void validate(const ReadoutSetup& setup);

}  // namespace hoplab
