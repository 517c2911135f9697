#pragma once
// The grids of a viability study (Zaytsev, Wu, Heim and Sproewitz): apex states, actions (the
// control chosen at each apex) and ground-height disturbances of the next stance. Every grid is
// a strictly ascending list; states and actions are numbered row-major (first axis slowest).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "hoplab/model/step_model.hpp"

namespace hoplab {

// What a state grid holds. Heights are absolute (the ground at 0), E = m g y + m vx^2 / 2.
enum class StateKind {
  height,             // y (m) at the energy level E; vx follows from E
  normalized_height,  // s = m g y / E at the energy level E (the literature's state)
  height_speed,       // (y, vx): energy changes from step to step (SLIPic with dE)
};

struct StateGrid {
  StateKind kind = StateKind::height;
  std::vector<double> first;  // y (m) or s
  std::vector<double> speed;  // vx (m/s); height_speed only
  double E = 0.0;             // J; height and normalized_height only

  std::size_t axes() const { return kind == StateKind::height_speed ? 2 : 1; }
  std::size_t size() const { return first.size() * (axes() == 2 ? speed.size() : 1); }
  // The two axes (the second empty for a one-axis grid) and state `index`'s coordinates.
  const std::vector<double>& axis(std::size_t a) const { return a == 0 ? first : speed; }
  std::array<double, 2> coordinates(std::size_t index) const;
  // "y" or "s": the name of the first coordinate.
  const char* first_name() const { return kind == StateKind::normalized_height ? "s" : "y"; }
  // The apex of state `index` at x, for a model of mass m under gravity g.
  Apex apex(std::size_t index, double x, double m, double g) const;
  // The grid coordinates of an apex: y, s = m g y / (m g y + m vx^2 / 2) (its own energy, as the
  // literature defines s), or (y, vx).
  std::array<double, 2> coordinates_of(const Apex& apex, double m, double g) const;
};

// What an action grid holds: alpha alone, or alpha with a stiffness or an energy change.
enum class ActionKind { alpha, alpha_k, alpha_dE };

struct ActionGrid {
  ActionKind kind = ActionKind::alpha;
  std::vector<double> alpha;   // rad
  std::vector<double> second;  // k (N/m) or dE (J); empty for ActionKind::alpha
  std::size_t size() const {
    return alpha.size() * (kind == ActionKind::alpha ? 1 : second.size());
  }
  // The command of action `index` (alpha-major).
  StepCommand command(std::size_t index) const;
  const char* second_name() const { return kind == ActionKind::alpha_k ? "k" : "dE"; }
};

// InputError naming `parameter` unless `values` is a non-empty, strictly ascending list of
// finite numbers ("state.s must be a non-empty strictly ascending list of finite numbers, got
// {0.5, 0.4}").
void check_grid_axis(const std::string& parameter, const std::vector<double>& values);

// InputError for an empty or unsorted axis, or a state outside the physical range of a model
// of mass m under gravity g: y > 0 and at most E / (m g), s in (0, 1], vx >= 0, E > 0.
void check_state_grid(const StateGrid& grid, double m, double g);
// InputError for an empty or unsorted axis, alpha outside (-pi/2, pi/2), k <= 0.
void check_action_grid(const ActionGrid& grid);
// InputError unless the disturbances are a strictly ascending list of finite heights that
// contains 0 (the nominal ground).
void check_disturbances(const std::vector<double>& disturbances);

}  // namespace hoplab
