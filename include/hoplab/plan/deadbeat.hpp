#pragma once
// Dead-beat control (paper sec. II.H, eq. 18): before each touchdown, solve with the model for
// the angle of attack (or the leg stiffness) that brings the next apex to its target height,
// given the apex, the energy change of the hop and the terrain. Works for any StepModel (SLIP,
// or SLIPic with its impact map and compensation); the simulated leg is planned with SLIPic.
#include <memory>
#include <string>

#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/commands.hpp"

namespace hoplab {

enum class PlannerControl { alpha, k };

struct PlannerOptions {
  PlannerControl control = PlannerControl::alpha;
  double alpha_min = 0.0, alpha_max = 1.0;  // rad, the alpha searched (control = alpha)
  double k_min = 500, k_max = 50000;        // N/m, the k searched (control = k)
  double alpha = 0.0;                       // rad, fixed alpha when control = k
  int scan = 32;                            // values scanned before refinement
  bool closest_when_infeasible = false;     // else an unreachable target is an InputError
};

struct Plan {
  StepCommand command;   // alpha (or k) and dE for the hop
  Apex predicted;        // the model's next apex with that command
  bool feasible = true;  // false: the closest choice, the target was out of reach
  double miss = 0.0;     // predicted.y - target y (m)
};

class DeadbeatPlanner {
 public:
  // Keeps its own copy of the model. Throws InputError for bad options.
  DeadbeatPlanner(const StepModel& model, const PlannerOptions& options);

  // Among several solutions, the one nearest the previous plan's (continuity from hop to hop).
  Plan plan(const Apex& apex, const HopTarget& target, const Terrain& terrain);

  const PlannerOptions& options() const { return options_; }
  const StepModel& model() const { return *model_; }

 private:
  std::unique_ptr<StepModel> model_;
  PlannerOptions options_;
  std::optional<double> previous_;
};

// The command law of a planned run: before hop i, the target of `commands` for hop i is planned
// from the hop's start apex. Each plan is appended to `plans` when given.
CommandLaw planned_command_law(DeadbeatPlanner& planner, const CommandSequence& commands,
                               const Terrain& terrain, std::vector<Plan>* plans = nullptr);

}  // namespace hoplab
