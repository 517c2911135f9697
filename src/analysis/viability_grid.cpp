#include "hoplab/analysis/viability_grid.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// "{0.1, 0.2, ..., 0.9} (9 values)": a list as an error message shows it.
std::string shown(const std::vector<double>& values) {
  if (values.empty()) return "an empty list";
  std::string text = "{" + format_number(values.front());
  if (values.size() > 2) text += ", ...";
  if (values.size() > 1) text += ", " + format_number(values.back());
  return text + "} (" + std::to_string(values.size()) + " values)";
}

void check_range(const std::string& parameter, const std::vector<double>& values, double lo,
                 bool lo_open, double hi, const std::string& rule) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if ((lo_open ? v > lo : v >= lo) && v <= hi) continue;
    throw InputError(parameter + "[" + std::to_string(i + 1) + "]", rule, format_number(v));
  }
}

}  // namespace

std::array<double, 2> StateGrid::coordinates(std::size_t index) const {
  if (axes() == 1) return {first[index], 0.0};
  return {first[index / speed.size()], speed[index % speed.size()]};
}

Apex StateGrid::apex(std::size_t index, double x, double m, double g) const {
  const std::array<double, 2> c = coordinates(index);
  switch (kind) {
    case StateKind::height_speed:
      return {x, c[0], c[1]};
    case StateKind::normalized_height:  // s = m g y / E
      return {x, c[0] * E / (m * g), std::sqrt(std::max(0.0, 2 * E * (1 - c[0]) / m))};
    case StateKind::height:
      break;
  }
  return {x, c[0], std::sqrt(std::max(0.0, 2 * (E - m * g * c[0]) / m))};
}

std::array<double, 2> StateGrid::coordinates_of(const Apex& apex, double m, double g) const {
  switch (kind) {
    case StateKind::height_speed:
      return {apex.y, apex.vx};
    case StateKind::normalized_height: {
      const double potential = m * g * apex.y;
      return {potential / (potential + 0.5 * m * apex.vx * apex.vx), 0.0};
    }
    case StateKind::height:
      break;
  }
  return {apex.y, 0.0};
}

StepCommand ActionGrid::command(std::size_t index) const {
  StepCommand command;
  if (kind == ActionKind::alpha) {
    command.alpha = alpha[index];
    return command;
  }
  command.alpha = alpha[index / second.size()];
  const double value = second[index % second.size()];
  if (kind == ActionKind::alpha_k)
    command.k = value;
  else
    command.dE = value;
  return command;
}

void check_grid_axis(const std::string& parameter, const std::vector<double>& values) {
  const std::string rule = "a non-empty strictly ascending list of finite numbers";
  if (values.empty()) throw InputError(parameter, rule, "an empty list");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      throw InputError(parameter + "[" + std::to_string(i + 1) + "]", "finite",
                       format_number(values[i]));
    if (i > 0 && !(values[i] > values[i - 1]))
      throw InputError(parameter + "[" + std::to_string(i + 1) + "]",
                       "> " + parameter + "[" + std::to_string(i) +
                           "] = " + format_number(values[i - 1]) + " (a strictly ascending list)",
                       format_number(values[i]));
  }
}

void check_state_grid(const StateGrid& grid, double m, double g) {
  const std::string name = std::string("state.") + grid.first_name();
  check_grid_axis(name, grid.first);
  if (grid.kind == StateKind::height_speed) {
    check_range(name, grid.first, 0.0, true, INFINITY, "> 0 (m, above the ground)");
    check_grid_axis("vx", grid.speed);
    check_range("vx", grid.speed, 0.0, false, INFINITY, ">= 0 (m/s)");
    return;
  }
  if (!(std::isfinite(grid.E) && grid.E > 0))
    throw InputError("E", "a finite energy level > 0 (J)", format_number(grid.E));
  if (grid.kind == StateKind::normalized_height) {
    check_range(name, grid.first, 0.0, true, 1.0, "in (0, 1] (s = m g y / E)");
    return;
  }
  const double top = grid.E / (m * g);
  check_range(name, grid.first, 0.0, true, top,
              "in (0, E / (m g)] = (0, " + format_number(top) + "] m (the energy level's reach)");
}

void check_action_grid(const ActionGrid& grid) {
  check_grid_axis("action.alpha", grid.alpha);
  check_range("action.alpha", grid.alpha, -M_PI / 2, true, std::nextafter(M_PI / 2, 0.0),
              "in (-pi/2, pi/2) rad");
  if (grid.kind == ActionKind::alpha) return;
  const std::string name = std::string("action.") + grid.second_name();
  check_grid_axis(name, grid.second);
  if (grid.kind == ActionKind::alpha_k)
    check_range(name, grid.second, 0.0, true, INFINITY, "> 0 (N/m)");
}

void check_disturbances(const std::vector<double>& disturbances) {
  check_grid_axis("terrain_disturbance", disturbances);
  for (double d : disturbances)
    if (std::abs(d) <= 1e-12) return;
  throw InputError("terrain_disturbance",
                   "a list that contains 0, the nominal ground (an odd count for a symmetric "
                   "hop.range)",
                   shown(disturbances));
}

}  // namespace hoplab
