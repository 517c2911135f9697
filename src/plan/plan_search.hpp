#pragma once
// The search behind DeadbeatPlanner::plan (private to src/plan): candidate controls stepped
// with the model, the exact roots of the apex miss, the footholds, and the trades of apex
// height or speed for a foothold away from the step edges.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/plan/deadbeat.hpp"

namespace hoplab {

inline constexpr int kSpeedLevels = 8;  // energy changes tried on each side of the target
// The share of each tolerance (and the inverse of the margin's) that a hop ahead may use.
inline constexpr double kLookaheadShare = 0.75;

// The options of a hop ahead: it starts from a predicted apex that the leg misses by a little,
// so it is planned with part of each tolerance held back, and a wider margin.
PlannerOptions cautious_options(const PlannerOptions& options);

// One control of a hop, stepped with the model.
struct Probe {
  double u = 0.0;     // alpha (rad) or k (N/m)
  double dE = 0.0;    // the hop's energy change (J)
  bool ok = false;    // the step reached its next apex
  Apex next;          // that apex
  double loss = 0.0;  // the impact loss of its touchdown (J, SLIPic)
  double foothold_x = 0.0;
  bool safe = false;  // ok, and the foothold at least the margin from every riser
  // Why a step that is not ok failed; for a foothold failure (edge_contact, in_gap) foothold_x
  // is where its foot touched down.
  Failure failure = Failure::none;
};

// Among candidates, the one whose control is nearest `near`, else the first (smallest).
const Probe& choose(const std::vector<Probe>& candidates, std::optional<double> near);

// The speed at the target height that the hop's energy implies; checks the target and the
// tolerances against it (InputError).
double target_speed(const StepModel& model, const PlannerOptions& options, const Apex& apex,
                    const HopTarget& target, const Terrain& terrain);

class PlanSearch {
 public:
  PlanSearch(const StepModel& model, StepData& data, const PlannerOptions& options,
             const Apex& apex, const Terrain& terrain, const HopTarget& target, double vx_target);

  Probe probe(double u, double dE);
  // The exact roots of the apex miss at energy change dE (probes that reached their apex); the
  // grid's probes go to `scanned` when given.
  std::vector<Probe> roots(double dE, std::vector<Probe>* scanned = nullptr);
  bool any_completed(const std::vector<Probe>& probes) const;
  // Visits the safe footholds for an apex within y_tolerance of the target (moving off a root
  // until the foothold clears the margin) or, at the target height, for an energy change that
  // keeps the apex speed within vx_tolerance, those that give up less (relative to their
  // tolerance) first, until `visit` returns true. The speed trades are searched only as far as
  // the visits go.
  void for_each_trade(const std::vector<Probe>& roots, const std::vector<Probe>& scanned,
                      std::optional<double> near, const std::function<bool(const Probe&)>& visit);
  // The scanned control (refined) whose apex is closest to the target, safe footholds first.
  Probe closest(const std::vector<Probe>& scanned);
  // Throws InfeasibleHop with the explanation of infeasibility_report.hpp.
  [[noreturn]] void throw_infeasible(const std::vector<Probe>& roots,
                                     const std::vector<Probe>& scanned);
  Plan plan_of(const Probe& p, bool adjusted, bool feasible) const;
  // The safe control nearest a root on each side, when its apex is within y_tolerance.
  void trade_height(const std::vector<Probe>& roots, const std::vector<Probe>& scanned,
                    std::vector<Probe>& out);
  // The safe roots at the energy change that moves the apex speed by `change` (m/s), the one
  // nearest `near` first.
  std::vector<Probe> trade_speed(double change, std::optional<double> near);
  double vx_target() const { return vx_target_; }

  std::string range_text() const;
  const StepModel& model() const { return model_; }
  StepData& data() const { return data_; }
  const PlannerOptions& options() const { return options_; }
  const Apex& apex() const { return apex_; }
  const Terrain& terrain() const { return terrain_; }
  const HopTarget& target() const { return target_; }
  bool by_alpha() const { return by_alpha_; }
  const std::string& last_failure() const { return last_failure_; }

 private:
  double miss(const Probe& p) const;
  // The foothold's horizontal uncertainty from the map's height error (noise_margin).
  double height_error_shift(const EventState& touchdown) const;
  // The roots between consecutive points (grid order), looking into gaps of failed controls.
  void roots_between(const std::vector<Probe>& points, double dE, int depth,
                     std::vector<Probe>& out);
  // The completed control nearest the failed one of a pair (one ok, one not), by bisection.
  Probe gap_edge(const Probe& a, const Probe& b, double dE);
  StepCommand command_at(double u, double dE) const;
  // The part of its tolerance a trade gives up.
  double cost(const Probe& p) const;

  const StepModel& model_;
  StepData& data_;
  const PlannerOptions& options_;
  const Apex& apex_;
  const Terrain& terrain_;
  const HopTarget& target_;
  const double vx_target_;
  const bool by_alpha_;
  std::vector<double> grid_;
  std::string last_failure_ = "no step completed";
};

}  // namespace hoplab
