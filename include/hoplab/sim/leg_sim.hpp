#pragma once
// The articulated leg simulated in ODE under the SLIPic controller (paper sec. III.A): flight
// with computed-torque posture tracking (flight_controller.hpp), touchdown when the foot sphere
// meets the terrain geoms, stance under eq. 12 with the pre-compressed virtual spring
// (stance_controller.hpp), lift-off when the spring is back at l0+ or the ground stops pushing.
// A run goes apex to apex for a number of hops and records a Trace; physical outcomes (a fall,
// no touchdown, divergence) come back as ok = false with the trace up to them.
#include <memory>
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/model/step_model.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/sim/leg_world.hpp"
#include "hoplab/sim/legsim_trace.hpp"
#include "hoplab/sim/sim_params.hpp"

namespace hoplab {

// One hop: apex -> touchdown -> stance -> lift-off -> next apex.
struct HopRecord {
  StepCommand command;  // alpha (and k, dE) of the hop
  // step.apex is the apex at the end of the hop, extrapolated from the first step past it;
  // step.dl, step.loss (eq. 16-17 from the measured pre-impact state), step.l0_stance = l0+.
  StepResult step;
  int slipping_steps = 0;         // stance steps with |F_t| > mu F_n (the impact step included)
  double max_friction_ratio = 0;  // largest |F_t| / F_n of the stance
  // The foot touched down on a riser's face or within the foot radius of a step edge (where a
  // real foot would slide off; the simulation's pinned foot holds).
  bool edge_contact = false;
  // The ground let go (normal force <= 0) with the leg still short of l0+ by more than 1 % of the
  // stance's compression: the leg could not follow eq. 12 to the end (near its reach the
  // controller demands torques that one ODE step cannot deliver) and the apex comes out low.
  bool early_liftoff = false;
  double peak_torque = 0;  // N m, largest |tau_hip|, |tau_knee| demand of the stance (eq. 12)
};

struct LegSimResult {
  bool ok = true;
  Failure failure = Failure::none;
  std::string detail;
  std::vector<HopRecord> hops;  // completed hops, then the failed one when !ok
  int hop = 0;                  // the hop that failed (from 1), 0 when ok
  Trace trace{legsim_trace_columns(), legsim_trace_units()};
  long ode_steps = 0;
};

// A run starts at `start` (vy = 0) with the leg already in the touchdown posture of hop 1
// (zero joint velocity, CoG at (start.x, start.y) moving at start.vx).
class LegSim {
 public:
  explicit LegSim(const LegSimParams& params);  // validates; throws InputError
  ~LegSim();

  // `command(hop, apex)` is asked at the start apex for hop 1 and at each lift-off for the next
  // hop, with the apex predicted from the ballistic lift-off state. A run never loses its hops:
  // a command that fails (CommandFailure, InputError: an alpha out of range, a dE the stance
  // cannot take) and Ctrl-C end it as a result like a fall, with every completed hop and row (a
  // command for hop k+1 that fails at hop k's lift-off lets hop k reach its apex). Throws
  // InputError for steps < 1, a bad start apex (check_apex) or a trace too large to record.
  LegSimResult run(const Apex& start, const CommandLaw& command, int steps, const Terrain& terrain);
  LegSimResult run(const Apex& start, const AlphaLaw& alpha, int steps, const Terrain& terrain);
  LegSimResult run(const Apex& start, double alpha, int steps, const Terrain& terrain);

  const LegSimParams& params() const { return params_; }

 private:
  struct Run;
  LegSimParams params_;
  std::unique_ptr<LegWorld> world_;
  std::unique_ptr<StepModel> reference_;
};

}  // namespace hoplab
