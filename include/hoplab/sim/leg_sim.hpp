#pragma once
// The articulated leg simulated in ODE under the SLIPic controller (paper sec. III.A): flight
// with computed-torque tracking (flight_controller.hpp) of a swing that retracts the foot to a
// clearance above the ground it passes and then extends it to the touchdown posture; contact
// with the ground in every phase (leg_world.hpp: unilateral, Coulomb friction); touchdown when
// the descending foot meets the terrain, wherever the leg is; stance under eq. 12 with the
// pre-compressed virtual spring (stance_controller.hpp); lift-off when the spring is back at
// l0+ or the ground stops pushing. Joint torques pass the actuators' limits (saturating).
// A run goes apex to apex for a number of hops and records a Trace; physical outcomes (a fall,
// no touchdown, divergence) come back as ok = false with the trace up to them.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/model/step_model.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/sim/leg_world.hpp"
#include "hoplab/sim/legsim_trace.hpp"
#include "hoplab/sim/sim_params.hpp"
#include "hoplab/sim/swing_trajectory.hpp"

namespace hoplab {

// One hop: apex -> touchdown -> stance -> lift-off -> next apex.
struct HopRecord {
  StepCommand command;  // alpha (and k, dE) of the hop
  // step.apex is the apex at the end of the hop, extrapolated from the first step past it;
  // step.dl, step.loss (eq. 16-17 from the measured pre-impact state), step.l0_stance = l0+.
  StepResult step;
  int slipping_steps = 0;         // stance steps in which the foot slid along the ground
  double max_friction_ratio = 0;  // largest |F_t| / F_n of the stance (at most mu)
  // |P_t| / P_n of the touchdown impulse, and whether it slid (the sticking impulse of eq. 5
  // would have left the friction cone).
  double impact_friction_ratio = 0;
  bool sliding_impact = false;
  // The foot touched down on a riser's face or within the foot radius of a step edge.
  bool edge_contact = false;
  // The ground let go (normal force <= 0) with the leg still short of l0+ by more than 1 % of the
  // stance's compression: the leg could not follow eq. 12 to the end and the apex comes out low.
  bool early_liftoff = false;
  double peak_torque = 0;  // N m, largest |tau_hip|, |tau_knee| demand of the stance (eq. 12)
  // Actuators: steps in which a demand exceeded the available torque (any phase), and the
  // largest demand of the hop (N m, either joint).
  int saturated_steps = 0;
  double peak_demand = 0;
  // The swing foot met the ground while rising (a scuff: its contact acted, the hop went on).
  int scuffs = 0;
  // The leg as it touched down (CoG to foot): angle from the vertical (rad, foot ahead > 0) and
  // length (m), against the commanded alpha and l0.
  double touchdown_alpha = 0, touchdown_length = 0;
  // Energy over the hop (J): the joints' actuator work, the ground's work on the foot (the
  // touchdown impact and sliding: <= 0), and the residual change of mechanical energy (kinetic
  // plus potential) that neither explains: the integrator's error.
  double actuator_work = 0, contact_work = 0, energy_residual = 0;
};

// The leg's state one ODE step past an apex: where a continuous run goes on from.
struct LegRunState {
  Apex apex;               // the apex (ballistic, between the step before and this one)
  BodySnapshot bodies;     // the bodies at that step
  bool foot_clear = true;  // the foot has left the ground since the last lift-off
  double t = 0;            // s, the run's time at that step
  SwingTrajectory swing;   // the flight's swing (in the run's time)
  double swing_alpha = 0;  // the touchdown alpha it is aimed at
};

struct LegSimResult {
  bool ok = true;
  Failure failure = Failure::none;
  std::string detail;
  std::vector<HopRecord> hops;  // completed hops, then the failed one when !ok
  int hop = 0;                  // the hop that failed (from 1), 0 when ok
  Trace trace{legsim_trace_columns(), legsim_trace_units()};
  long ode_steps = 0;
  // The leg at the run's last apex (set when the run reached it): a later run can go on from it.
  std::optional<LegRunState> end;
};

// A run starts at `start` (vy = 0) with the leg already in the touchdown posture of hop 1
// (zero joint velocity, CoG at (start.x, start.y) moving at start.vx), or, given `from`, with
// the leg as it was at that apex (moved to `start`'s position and speed).
class LegSim {
 public:
  explicit LegSim(const LegSimParams& params);  // validates; throws InputError
  ~LegSim();

  // `command(hop, apex)` is asked at the start apex for hop 1 and at each lift-off for the next
  // hop, with the apex predicted from the ballistic lift-off state. A run never loses its hops:
  // a command that fails (CommandFailure, InputError: an alpha out of range, a dE the stance
  // cannot take) and Ctrl-C end it as a result like a fall, with every completed hop and row (a
  // command for hop k+1 that fails at hop k's lift-off lets hop k reach its apex). Throws
  // InputError for steps < 1, a bad start apex (check_apex) or a trace too large to record, and
  // for a run started while this simulation runs (from its own terrain or command callback:
  // one ODE world cannot run two runs).
  LegSimResult run(const Apex& start, const CommandLaw& command, int steps, const Terrain& terrain,
                   const LegRunState* from = nullptr);
  LegSimResult run(const Apex& start, const AlphaLaw& alpha, int steps, const Terrain& terrain);
  LegSimResult run(const Apex& start, double alpha, int steps, const Terrain& terrain);

  const LegSimParams& params() const { return params_; }

 private:
  struct Run;
  LegSimParams params_;
  bool running_ = false;
  std::unique_ptr<LegWorld> world_;
  std::unique_ptr<const StepModel> reference_;  // SLIPic for the trace's cog_ref columns
  std::unique_ptr<StepData> reference_data_;
};

}  // namespace hoplab
