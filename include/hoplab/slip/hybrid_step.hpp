#pragma once
// The hybrid step shared by SLIP and SLIPic (docs/ARCHITECTURE.md): closed-form flight to touchdown ->
// touchdown reset -> stance (eq. 1) -> lift-off at the stance rest length -> closed-form flight
// to the next apex, with trajectory rows. The models differ only in the reset they plug in:
// the identity (SLIP), or the leg's impact map and pre-compression (SLIPic, eq. 15-17).
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"
#include "hoplab/slip/spring.hpp"
#include "hoplab/slip/stance.hpp"

namespace hoplab {

inline constexpr double flight_horizon = 10.0;  // s, longest descent before no_touchdown

// The start of stance that a touchdown reset makes from the touchdown state.
struct StanceStart {
  double vx = 0.0, vy = 0.0;                   // CoG velocity after the reset
  LegSpring spring = LegSpring::linear(0, 0);  // stance spring; lift-off at its rest length
  double dl = 0.0, loss = 0.0;                 // copied to StepResult (SLIPic)
};

// What distinguishes one hybrid model from another: the jump at touchdown.
class TouchdownReset {
 public:
  virtual ~TouchdownReset() = default;
  // Checks the command before the step runs; throws InputError (plain SLIP takes no dE).
  virtual void check(const StepCommand& command) const = 0;
  // The start of stance from the touchdown state, for the stance stiffness k (N/m at rest at the
  // touchdown length). May throw InputError (a dE the leg cannot store).
  virtual StanceStart reset(const EventState& touchdown, const StepCommand& command,
                            double k) const = 0;
};

struct HybridSystem {
  double m = 0.0, g = 0.0;        // mass of the CoG (kg), gravity (m/s^2)
  double l0 = 0.0;                // touchdown length: the leg held in flight (m)
  double rtol = 0.0, atol = 0.0;  // stance tolerances
  EdgeContactRule edge;           // what a touchdown at a step edge is
};

// The system of a SLIP parameter set (tolerances defaulted per integrator).
HybridSystem hybrid_system(const SlipParams& params);

// Columns of the rows hybrid_step writes:
// t, x, y, vx, vy, phase, foot_x, foot_y, l, F_leg, E_kin, E_pot, E_spring, E_total.
std::vector<std::string> hybrid_trajectory_columns();

// Checks shared by the models' step(): the apex (check_apex: |x| <= 1e6 m, finite y, vx >= 0),
// alpha finite and in (-pi/2, pi/2), k > 0 when set. Throws InputError(parameter, ...).
void check_step_input(const Apex& start, const StepCommand& command);

// One apex-to-apex step. The reset runs before any row is written (it may throw InputError).
// Unless the edge rule allows it, a touchdown on a riser's face or within the foot radius of a
// step edge is the failure edge_contact; a CoG that meets the ground in flight or is in it at
// lift-off is a fall.
// Rows: hybrid_trajectory_columns(); E_spring is the stance spring's energy,
// so a pre-compressed spring holds energy from touchdown on. A reset that changes the state
// (velocity or rest length) writes a pre-impact flight row and a post-impact stance row at the
// touchdown time. StepResult::l0_stance is the stance spring's rest length.
StepResult hybrid_step(const HybridSystem& system, StanceIntegrator& stance, const Apex& start,
                       const StepCommand& command, double k, const Terrain& terrain,
                       StepRecorder* recorder, const TouchdownReset& reset);

}  // namespace hoplab
