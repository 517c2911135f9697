#pragma once
// The simulated leg as a StepModel: one ODE run from an apex to the next, so the apex-map
// analysis (fixed points, basins, stability maps) and the dead-beat planner work on it as on
// SLIP and SLIPic (docs/ARCHITECTURE.md). Each step starts at the apex with the leg in its touchdown
// posture and zero joint velocity, as LegSim::run does. Trajectory rows are the simulation's
// own (legsim_trace_columns), every trace_dt of the parameters.
#include <memory>

#include "hoplab/sim/leg_sim.hpp"

namespace hoplab {

class LegSimStepModel final : public StepModel {
 public:
  // Validates the parameters (InputError).
  explicit LegSimStepModel(const LegSimParams& params);

  StepResult step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                  StepRecorder* recorder = nullptr) override;
  std::unique_ptr<StepModel> clone() const override;

  double mass() const override { return sim_.params().leg.total_mass(); }
  double gravity() const override { return sim_.params().g; }
  double stiffness() const override {
    return stiffness_at_rest(sim_.params().spring, sim_.params().l0);
  }
  double touchdown_length() const override { return sim_.params().l0; }
  std::string name() const override { return "legsim"; }
  std::vector<std::string> trajectory_columns() const override { return legsim_trace_columns(); }
  nlohmann::json parameters() const override { return to_json(sim_.params()); }
  // Copies of it step at once on several threads: each has its own ODE world with its own
  // threading implementation (leg_world.cpp), and the foot contact is closed form, so no ODE
  // state is shared. One copy is still used by one thread at a time.
  bool thread_safe() const override { return true; }

 private:
  LegSim sim_;
};

}  // namespace hoplab
