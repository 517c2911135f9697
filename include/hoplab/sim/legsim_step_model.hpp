#pragma once
// The simulated leg as a StepModel: one ODE run from an apex to the next, so the apex-map
// analysis (fixed points, basins, stability maps) and the dead-beat planner work on it as on
// SLIP and SLIPic (docs/ARCHITECTURE.md). Two return maps:
// - continuous (the leg that runs): a step starts from the leg's state at the previous apex.
//   A step from the apex the model's last step ended at goes on from the leg as that step left
//   it (so iterating the map is a continuous run, hop for hop); a step from any other apex
//   first runs one lead-in hop from it and starts from the leg's joint state at the lead-in's
//   apex, moved to this apex (so a fixed point of the map is a hop that repeats itself with the
//   joint state it leaves). A lead-in that fails is the step's failure.
// - reset (the paper's idealisation): each step starts with the leg in its touchdown posture
//   and zero joint velocity, as the first hop of LegSim::run.
// Trajectory rows are the simulation's own (legsim_trace_columns), every trace_dt.
#include <memory>
#include <optional>

#include "hoplab/sim/leg_sim.hpp"

namespace hoplab {

enum class LegReturnMap { continuous, reset };
const char* return_map_name(LegReturnMap map);

class LegSimStepModel final : public StepModel {
 public:
  // Validates the parameters (InputError).
  explicit LegSimStepModel(const LegSimParams& params, LegReturnMap map = LegReturnMap::continuous);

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
  nlohmann::json parameters() const override;
  LegReturnMap return_map() const { return map_; }
  // Copies of it step at once on several threads: each has its own ODE world with its own
  // threading implementation (leg_world.cpp), and the foot contact is closed form, so no ODE
  // state is shared. One copy is still used by one thread at a time (a copy starts without the
  // leg state its original's last step left).
  bool thread_safe() const override { return true; }

 private:
  // The leg state to start a continuous step from `start` (a lead-in hop where needed), or the
  // lead-in's failure.
  const LegRunState* running_state(const Apex& start, const StepCommand& command,
                                   const Terrain& terrain, StepResult& failure);

  LegSim sim_;
  LegReturnMap map_;
  std::optional<LegRunState> last_;  // the leg at the apex the last step ended at
};

}  // namespace hoplab
