#pragma once
// The simulated leg as a StepModel: one ODE run from an apex to the next, so the apex-map
// analysis (fixed points, basins, stability maps) and the dead-beat planner work on it as on
// SLIP and SLIPic (docs/ARCHITECTURE.md). Two return maps:
// - continuous (the leg that runs): a step starts from the leg's state at the previous apex.
//   A step from the apex the last step in the same data ended at goes on from the leg as that
//   step left it (so iterating the map is a continuous run, hop for hop); a step from any other
//   apex first runs one lead-in hop from it and starts from the leg's joint state at the lead-in's
//   apex, moved to this apex (so a fixed point of the map is a hop that repeats itself with the
//   joint state it leaves). A lead-in that fails is the step's failure.
// - reset (the paper's idealisation): each step starts with the leg in its touchdown posture
//   and zero joint velocity, as the first hop of LegSim::run.
// Trajectory rows are the simulation's own (legsim_trace_columns), every trace_dt. The model is
// the parameters and the map; the ODE world, the SLIPic reference and the leg state a
// continuous step goes on from are its data (LegSimData), one per thread.
#include <memory>
#include <optional>

#include "hoplab/sim/leg_sim.hpp"

namespace hoplab {

enum class LegReturnMap { continuous, reset };
const char* return_map_name(LegReturnMap map);

// The workspace of a LegSimStepModel's steps: a simulation (its ODE world) and the leg at the
// apex the last step in it ended at.
struct LegSimData final : StepData {
  explicit LegSimData(const LegSimParams& params) : sim(params) {}
  LegSim sim;
  std::optional<LegRunState> last;
};

class LegSimStepModel final : public StepModel {
 public:
  // Validates the parameters (InputError).
  explicit LegSimStepModel(const LegSimParams& params, LegReturnMap map = LegReturnMap::continuous);

  std::unique_ptr<StepData> make_data() const override;
  StepResult step(StepData& data, const Apex& start, const StepCommand& command,
                  const Terrain& terrain, StepRecorder* recorder = nullptr) const override;

  double mass() const override { return params_.leg.total_mass(); }
  double gravity() const override { return params_.g; }
  double stiffness() const override { return stiffness_at_rest(params_.spring, params_.l0); }
  double touchdown_length() const override { return params_.l0; }
  std::string name() const override { return "legsim"; }
  std::vector<std::string> trajectory_columns() const override { return legsim_trace_columns(); }
  nlohmann::json parameters() const override;
  LegReturnMap return_map() const { return map_; }
  // Two data step at once on two threads: each has its own ODE world with its own threading
  // implementation (leg_world.cpp), and the foot contact is closed form, so no ODE state is
  // shared. One data is used by one thread at a time.
  bool thread_safe() const override { return true; }

 private:
  LegSimParams params_;
  LegReturnMap map_;
};

}  // namespace hoplab
