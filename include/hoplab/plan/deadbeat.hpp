#pragma once
// Dead-beat control (paper sec. II.H, eq. 18): before each touchdown, solve with the model for
// the angle of attack (or the leg stiffness) that brings the next apex to its target height,
// given the apex, the energy change of the hop and the terrain. Works for any StepModel (SLIP,
// or SLIPic with its impact map and compensation); the simulated leg is planned with SLIPic.
//
// Foothold-aware planning: with a foothold margin, only plans whose touchdown lies at least the
// margin from every step edge (a riser of the terrain's profile) count. When none reaches the
// target exactly, the planner may aim the apex up to y_tolerance from the target height, or change
// the hop's energy so that the apex speed moves by up to vx_tolerance, and flags the plan
// adjusted; only when nothing fits is the hop infeasible. With lookahead, a plan whose next hop
// has no plan gives way to one (of the exact plans, then the trades) whose next hop has. A plan
// depends only on its inputs: the planner keeps no memory of earlier calls (a run passes the
// previous hop's control as `near` when continuity is on, and the next hop's target).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
  double foothold_margin = 0.0;             // m, least distance of a foothold from a riser (0: any)
  double y_tolerance = 0.0;                 // m, apex height the planner may give up for a foothold
  double vx_tolerance = 0.0;                // m/s, apex speed it may give up (through the hop's dE)
  // In a run, among several plans the one nearest the previous hop's control; false: the
  // smallest control value.
  bool continuity = true;
  // Hops looked ahead (0 to 2): in a run, prefer a plan from whose predicted apex the next hop
  // has a plan too (an exact one or a trade), and with 2 one whose next hop has such a plan
  // (else the plan that reaches furthest), so a hop does not leave the next foot nowhere safe to
  // land; 0: plan each hop alone.
  int lookahead = 0;
};

// Every option, by the names of hop.deadbeat (a study's checkpoint records a planner by them).
nlohmann::json to_json(const PlannerOptions& options);

struct Plan {
  StepCommand command;      // alpha (or k) and dE for the hop
  Apex predicted;           // the model's next apex with that command
  bool feasible = true;     // false: the closest choice, the target was out of reach
  bool adjusted = false;    // the apex height or speed was traded for a foothold
  double miss = 0.0;        // predicted.y - target y (m)
  double foothold_x = 0.0;  // m, where the foot touches down
  // m, horizontal distance of the foothold from the nearest riser (+inf beyond 1 m or none)
  double edge_distance = 0.0;
};

class DeadbeatPlanner {
 public:
  // Shares the (const) model and plans in a workspace of its own. Throws InputError for bad
  // options.
  DeadbeatPlanner(std::shared_ptr<const StepModel> model, const PlannerOptions& options);

  // Among several plans, the one whose control is nearest `near`, else the smallest. Throws
  // InputError when no plan fits (and options().closest_when_infeasible is false), for a target
  // above the energy level, for tolerances that make the target meaningless, or a foothold
  // margin on a terrain without a profile (a Lua function).
  // The target of the hop `ahead` hops after this one, from its start apex; nullopt when the run
  // ends before it.
  using NextTarget = std::function<std::optional<HopTarget>(int ahead, const Apex& apex)>;
  // With `next_target` and lookahead, the plan prefers one whose next hops have plans.
  Plan plan(const Apex& apex, const HopTarget& target, const Terrain& terrain,
            std::optional<double> near = std::nullopt, const NextTarget& next_target = {});

  const PlannerOptions& options() const { return options_; }
  const StepModel& model() const { return *model_; }

 private:
  // The speed at the target height that the hop's energy implies; checks the target and the
  // tolerances against it (InputError).
  double checked_speed(const Apex& apex, const HopTarget& target, const Terrain& terrain) const;
  // How many of the hops from the one `ahead` hops on (from `apex`) have plans in a row, up to
  // depth: 0 when that hop has none, depth when a chain of plans reaches that far.
  int horizon(const Apex& apex, int ahead, int depth, const Terrain& terrain,
              const NextTarget& next_target);

  std::shared_ptr<const StepModel> model_;
  std::unique_ptr<StepData> data_;  // the workspace of the planner's probe steps
  PlannerOptions options_;
};

// The command law of a planned run of `hops` hops (0: not known): before hop i, the target of
// `commands` for hop i is planned from the hop's start apex (near the previous hop's control
// when options().continuity; looking ahead no further than the last hop). Each plan is appended
// to `plans` when given. A hop without a plan throws CommandFailure (infeasible), so the run
// ends there with its hops kept.
CommandLaw planned_command_law(DeadbeatPlanner& planner, const CommandSequence& commands,
                               const Terrain& terrain, std::vector<Plan>* plans = nullptr,
                               int hops = 0);

}  // namespace hoplab
