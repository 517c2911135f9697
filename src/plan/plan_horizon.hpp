#pragma once
// The receding-horizon search behind DeadbeatPlanner::plan with horizon H > 1 (private to
// src/plan). It chooses the controls of H hops jointly and returns the first.
//
// Candidates of a hop (from its start apex and target, as the one-hop planner finds them): the
// exact roots with a safe foothold, the height trades (the safe control nearest a root, apex
// within y_tolerance), and the speed trades (the safe roots at the energy change that moves the
// apex speed by j/8 of vx_tolerance, j = 1..8, either side). The hops after the first are
// checked as the lookahead checks them: tolerances at kLookaheadShare, the margin divided by it
// (DeadbeatPlanner::plan_horizon searches again with the full ones when every sequence of the
// cautious search dead-ends before the horizon).
//
// Cost of a sequence: the sum over its hops of
//   ((y - y_target) / y_tolerance)^2 + ((vx - vx_target) / vx_tolerance)^2
//     + kEffortWeight (dE / (m g l0))^2
// at each predicted apex (a term whose tolerance is 0 is left out: its miss is 0 to the roots'
// precision), with y_target and vx_target the commanded apex of that hop. Trading speed now and
// winning it back later costs the deviation at the apexes in between only; the effort term
// prefers, of equal deviations, the plan that pumps less energy through pre-compression.
// A sequence that reaches more hops beats one that dead-ends sooner, whatever their costs.
//
// Search: depth-first branch and bound. A hop's candidates come in order of a lower bound of
// their cost (the exact roots and height trades first, then the speed levels outwards), so a
// branch stops as soon as its cost so far plus the bound reaches the best complete sequence's;
// apex states met again at the same depth with no lower cost are not expanded twice (apexes
// equal to 1e-4 m and 1e-4 m/s). Deterministic: no randomness, ties keep the order above (the
// first hop's exact roots with the one nearest `near` first).
#include <map>
#include <optional>
#include <tuple>

#include "hoplab/plan/deadbeat.hpp"
#include "plan_search.hpp"

namespace hoplab {

inline constexpr double kEffortWeight = 1e-3;

// The best sequence's first hop. `hops`: how many hops of the horizon the sequence plans (0: the
// first hop has no candidate, `first` unset).
struct HorizonChoice {
  std::optional<Probe> first;
  bool traded = false;  // the first hop trades apex height or speed
  double cost = 0.0;    // the sequence's cost
  int hops = 0;
};

// Whether any sequence of candidates crosses a number of hops (DeadbeatPlanner::crossing).
struct SequenceSearch {
  bool decided = true;  // false: the search budget ran out first
  bool exists = false;
  int hops = 0;  // the most hops of a sequence found
};

class HorizonSearch {
 public:
  // `cautious`: the options of the hops after the first; `next_target` as DeadbeatPlanner::plan.
  HorizonSearch(const StepModel& model, StepData& data, const PlannerOptions& options, const PlannerOptions& cautious,
                const Terrain& terrain, const DeadbeatPlanner::NextTarget& next_target);

  HorizonChoice first_hop(const Apex& apex, const HopTarget& target, std::optional<double> near);
  // Depth-first for any sequence of `hops` hops (no costs: the first found ends the search),
  // expanding at most `max_searches` hops.
  SequenceSearch any_sequence(const Apex& apex, const HopTarget& target, int hops,
                              int max_searches);

 private:
  struct Candidate {
    Probe probe;
    double cost = 0.0;
    bool traded = false;
  };
  // Visits the sequences from `apex` at hop `index` (0: the first) with `cost` so far.
  void expand(const Apex& apex, const HopTarget& target, int index, double cost,
              std::optional<double> near);
  // The candidates of speed level `level` (0: the exact roots and the height trades; +-j: the
  // speed trades of j / kSpeedLevels of vx_tolerance), cheapest first.
  std::vector<Candidate> candidates(PlanSearch& search, const std::vector<Probe>& roots,
                                    const std::vector<Probe>& scanned, const HopTarget& target,
                                    int level, const PlannerOptions& options,
                                    std::optional<double> near);
  double hop_cost(const Probe& p, const HopTarget& target, double vx_target,
                  const PlannerOptions& options) const;
  // The sequence so far (`hops` hops, `cost`) as the best when it beats it.
  void record(int hops, double cost);
  bool complete() const { return best_.hops == horizon_; }
  // True when the apex was expanded at this depth before with no higher cost (then it is not).
  bool seen_cheaper(int index, const Apex& apex, double cost);

  const StepModel& model_;
  StepData& data_;
  const PlannerOptions& options_;
  const PlannerOptions& cautious_;
  const Terrain& terrain_;
  const DeadbeatPlanner::NextTarget& next_target_;
  int horizon_;            // hops of a complete sequence
  bool any_ = false;       // any_sequence: the first complete sequence ends the search
  int searches_left_ = 0;  // any_sequence: hops it may still expand
  HorizonChoice best_;
  Candidate current_first_;
  std::map<std::tuple<int, long long, long long, long long>, double> seen_;
};

}  // namespace hoplab
