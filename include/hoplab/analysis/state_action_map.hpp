#pragma once
// The state-action map of a viability study: for every state, action and ground disturbance of
// the grids, where one step goes: the next apex, or the failure the model reported, or the
// model's refusal of the command at that state (an energy change the leg cannot store). A pure
// data structure: analysis/viability_study.hpp fills it from a model, tests fill it by hand.
#include <cstddef>
#include <string>
#include <vector>

#include "hoplab/analysis/viability_grid.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

struct Transition {
  Apex next;                        // the next apex (when ok())
  Failure failure = Failure::none;  // what the model reported
  bool refused = false;             // the model refused the command from this state (InputError)
  bool cell_error = false;          // the study's cell of this state raised (on_error = "record")
  bool ok() const { return failure == Failure::none && !refused && !cell_error; }
};

// Outcome codes of a transition besides the model's failures (their Failure values, > 0) and an
// apex on the grid (0): in traces, CSV files and the study's cells.
inline constexpr int kOffGrid = -1;    // an apex that lands on no cell of the grid
inline constexpr int kRefused = -2;    // a command the model refused from that apex
inline constexpr int kCellError = -3;  // the state's cell raised

// Bytes a study of this size needs (the map, the landing table and the kernel's reverse edges),
// and the most hoplab allocates for one: a larger grid is refused before anything is allocated.
double viability_bytes(double states, double actions, double disturbances);
inline constexpr double kMaxViabilityBytes = 4.0 * 1024 * 1024 * 1024;
// InputError naming the sizes when a map of this size exceeds kMaxViabilityBytes;
// std::runtime_error "out of memory: ..." when that memory cannot be had now.
void check_viability_size(double states, double actions, double disturbances);

class StateActionMap {
 public:
  // Every transition starts as a failure none with NaN next apex. `disturbances` must contain 0
  // (a value within 1e-12 m of 0 is taken as exactly 0); mass and gravity turn apexes into
  // normalized heights. InputError when the grids are larger than kMaxViabilityBytes allows.
  StateActionMap(StateGrid states, ActionGrid actions, std::vector<double> disturbances,
                 double mass, double gravity);

  const StateGrid& states() const { return states_; }
  const ActionGrid& actions() const { return actions_; }
  const std::vector<double>& disturbances() const { return disturbances_; }
  std::size_t state_count() const { return n_states_; }
  std::size_t action_count() const { return n_actions_; }
  std::size_t disturbance_count() const { return disturbances_.size(); }
  std::size_t nominal() const { return nominal_; }  // the index of disturbance 0
  double mass() const { return mass_; }
  double gravity() const { return gravity_; }

  // Pair index of (state, action), and the transition of (state, action, disturbance).
  std::size_t pair(std::size_t state, std::size_t action) const {
    return state * n_actions_ + action;
  }
  Transition& at(std::size_t state, std::size_t action, std::size_t disturbance) {
    return transitions_[pair(state, action) * disturbances_.size() + disturbance];
  }
  const Transition& at(std::size_t state, std::size_t action, std::size_t disturbance) const {
    return transitions_[pair(state, action) * disturbances_.size() + disturbance];
  }
  // The grid coordinates of a transition's next apex.
  std::array<double, 2> next_coordinates(const Transition& t) const {
    return states_.coordinates_of(t.next, mass_, gravity_);
  }

 private:
  StateGrid states_;
  ActionGrid actions_;
  std::vector<double> disturbances_;
  std::size_t n_states_, n_actions_, nominal_ = 0;
  double mass_, gravity_;
  std::vector<Transition> transitions_;
};

}  // namespace hoplab
