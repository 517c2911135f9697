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
// has no plan gives way to one (of the exact plans, then the trades) whose next hop has. With a
// horizon of H > 1 hops, the plan is the first hop of the least-cost sequence of H hops
// (src/plan/plan_horizon.hpp). A hop without a plan throws InfeasibleHop, naming the constraint
// (infeasibility.hpp). The planner may plan on a map of the ground (sensing horizon, noise). A plan
// depends only on its inputs: the planner keeps no memory of earlier calls (a run passes the
// previous hop's control as `near` when continuity is on, and the next hop's target).
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/commands.hpp"
#include "hoplab/plan/infeasibility.hpp"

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
  // m, a foothold's lifted-off foot must pass every step up ahead this far above the top of its
  // riser, its path taken to rise at 45 degrees (swing_meets_step, model/foothold.hpp;
  // docs/PLANNING.md); 0: no such rule.
  double swing_clearance = 0.0;
  // In a run, among several plans the one nearest the previous hop's control; false: the
  // smallest control value.
  bool continuity = true;
  // Hops looked ahead (0 to 2): in a run, prefer a plan from whose predicted apex the next hop
  // has a plan too (an exact one or a trade), and with 2 one whose next hop has such a plan
  // (else the plan that reaches furthest), so a hop does not leave the next foot nowhere safe to
  // land; 0: plan each hop alone.
  int lookahead = 0;
  // Hops planned jointly (1 to kMaxHorizon): with more than 1, the plan of this hop is the first
  // hop of the least-cost sequence of controls over that many hops (plan_horizon.hpp states the
  // cost), re-planned at every hop (receding horizon); 1: this hop alone, as above.
  int horizon = 1;
  // What the planner knows of the ground (terrain_knowledge.hpp): the profile up to this far
  // ahead of the CoG (m; infinity: all of it), beyond it the last known height, flat; and its
  // map's error, a normal offset of each step of this standard deviation (m) drawn from
  // noise_seed. The run steps on the true ground.
  double sensing_horizon = INFINITY;
  double terrain_noise = 0.0;
  std::uint64_t noise_seed = 1;
  // Robust plans on a noisy map (standard deviations, 0: off): a foothold counts only if it is
  // clear by foothold_margin + noise_margin * terrain_noise * |vx / vy| of the foot at touchdown
  // (the touchdown's horizontal shift for that height error); a hop with no such plan is planned
  // with the plain margin.
  double noise_margin = 0.0;
};
inline constexpr int kMaxHorizon = 4;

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
  // With horizon > 1: the cost of the horizon's plan (plan_horizon.hpp), and how many of its
  // hops have plans (horizon, or fewer when every sequence dead-ends before the last hop).
  double horizon_cost = 0.0;
  int horizon_hops = 1;
};

class DeadbeatPlanner {
 public:
  // Shares the (const) model and plans in a workspace of its own. Throws InputError for bad
  // options.
  DeadbeatPlanner(std::shared_ptr<const StepModel> model, const PlannerOptions& options);

  // Among several plans, the one whose control is nearest `near`, else the smallest. Throws
  // InfeasibleHop (an InputError explaining which constraint has no solution) when no plan fits
  // (and options().closest_when_infeasible is false), InputError for a target
  // above the energy level, for tolerances that make the target meaningless, or a foothold
  // margin on a terrain without a profile (a Lua function).
  // The target of the hop `ahead` hops after this one, from its start apex; nullopt when the run
  // ends before it.
  using NextTarget = std::function<std::optional<HopTarget>(int ahead, const Apex& apex)>;
  // With `next_target` and lookahead, the plan prefers one whose next hops have plans.
  Plan plan(const Apex& apex, const HopTarget& target, const Terrain& terrain,
            std::optional<double> near = std::nullopt, const NextTarget& next_target = {});

  // The terrain benchmark's oracle: whether some sequence of this planner's hop candidates (exact
  // roots, height and speed trades at its tolerances and margin, on every hop alike) crosses
  // `hops` hops from `apex` toward the targets (`next_target` as for plan; empty: the targets of
  // a run with no commands, the height target.y and dE = 0 on every hop after the first).
  // Depth-first, an apex state met again (to 1e-4) not expanded twice, at most `max_searches`
  // hops expanded (else undecided: decided false, never a proof of infeasibility).
  struct Crossing {
    bool decided = true;
    bool crossable = false;
    int hops = 0;  // the most hops a sequence found crosses
  };
  Crossing crossing(const Apex& apex, const HopTarget& target, const Terrain& terrain, int hops,
                    const NextTarget& next_target = {}, int max_searches = 20000);

  const PlannerOptions& options() const { return options_; }
  const StepModel& model() const { return *model_; }

 private:
  // How many of the hops from the one `ahead` hops on (from `apex`) have plans in a row, up to
  // depth: 0 when that hop has none, depth when a chain of plans reaches that far.
  int reach_ahead(const Apex& apex, int ahead, int depth, const Terrain& terrain,
                  const NextTarget& next_target);
  // plan_known() with noise_margin, else (no robust plan) without it.
  Plan plan_robust(const Apex& apex, const HopTarget& target, const Terrain& map,
                   std::optional<double> near, const NextTarget& next_target);
  // plan() on the ground as the planner knows it (`terrain` is its map).
  Plan plan_known(const Apex& apex, const HopTarget& target, const Terrain& terrain,
                  std::optional<double> near, const NextTarget& next_target);
  // The plan of one hop (horizon 1), with lookahead.
  Plan plan_one_hop(const Apex& apex, const HopTarget& target, const Terrain& terrain,
                    std::optional<double> near, const NextTarget& next_target);
  // The first hop of the horizon's best sequence (plan_horizon.hpp); nullopt when the first hop
  // has no candidate.
  // The targets of the hops ahead: `next_target`, or holding the apex `target` aims at.
  NextTarget targets_ahead(const Apex& apex, const HopTarget& target, const Terrain& terrain,
                           const NextTarget& next_target) const;
  std::optional<Plan> plan_horizon(const Apex& apex, const HopTarget& target,
                                   const Terrain& terrain, std::optional<double> near,
                                   const NextTarget& next_target);

  std::shared_ptr<const StepModel> model_;
  std::unique_ptr<StepData> data_;  // the workspace of the planner's probe steps
  PlannerOptions options_;
};

// The command law of a planned run of `hops` hops (0: not known): before hop i, the target of
// `commands` for hop i is planned from the hop's start apex (near the previous hop's control
// when options().continuity; looking ahead no further than the last hop). Each plan is appended
// to `plans` when given. A hop without a plan throws CommandFailure (infeasible), so the run
// ends there with its hops kept, and its explanation goes to `infeasible` when given.
CommandLaw planned_command_law(DeadbeatPlanner& planner, const CommandSequence& commands,
                               const Terrain& terrain, std::vector<Plan>* plans = nullptr,
                               int hops = 0, Infeasibility* infeasible = nullptr);

}  // namespace hoplab
