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

// One control of a hop, stepped with the model.
struct Probe {
  double u = 0.0;     // alpha (rad) or k (N/m)
  double dE = 0.0;    // the hop's energy change (J)
  bool ok = false;    // the step reached its next apex
  Apex next;          // that apex
  double loss = 0.0;  // the impact loss of its touchdown (J, SLIPic)
  double foothold_x = 0.0;
  bool safe = false;  // ok, and the foothold at least the margin from every riser
};

// Among candidates, the one whose control is nearest `near`, else the first (smallest).
const Probe& choose(const std::vector<Probe>& candidates, std::optional<double> near);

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
  [[noreturn]] void throw_infeasible(const std::vector<Probe>& roots,
                                     const std::vector<Probe>& scanned) const;
  Plan plan_of(const Probe& p, bool adjusted, bool feasible) const;

  std::string range_text() const;
  const std::string& last_failure() const { return last_failure_; }

 private:
  double miss(const Probe& p) const;
  // The roots between consecutive points (grid order), looking into gaps of failed controls.
  void roots_between(const std::vector<Probe>& points, double dE, int depth,
                     std::vector<Probe>& out);
  // The completed control nearest the failed one of a pair (one ok, one not), by bisection.
  Probe gap_edge(const Probe& a, const Probe& b, double dE);
  StepCommand command_at(double u, double dE) const;
  // The safe control nearest a root on each side, when its apex is within y_tolerance.
  void trade_height(const std::vector<Probe>& roots, const std::vector<Probe>& scanned,
                    std::vector<Probe>& out);
  // The safe roots at the energy change that moves the apex speed by `change` (m/s).
  std::vector<Probe> trade_speed(double change, std::optional<double> near);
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
