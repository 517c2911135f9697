#include <cmath>

#include "analysis_detail.hpp"
#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace analysis_detail {

ApexMapResult try_apex_map(const StepModel& model, StepData& data, double y, double E,
                           const StepCommand& command, const Terrain& terrain) {
  ApexMapResult out;
  double kinetic = E - model.mass() * model.gravity() * y;
  if (!(kinetic >= 0)) {
    out.failure = Failure::apex_below_touchdown;
    out.detail = "energy level too low for the height";
    return out;
  }
  StepResult step =
      model.step(data, {0.0, y, std::sqrt(2 * kinetic / model.mass())}, command, terrain);
  out.ok = step.ok;
  out.failure = step.failure;
  out.detail = step.detail;
  out.y = step.apex.y;
  out.vx = step.apex.vx;
  return out;
}

void check_command(const StepCommand& command) {
  validate(command);
}

void check_scan(double E, const char* lo_name, double lo, const char* hi_name, double hi, int n) {
  require_finite("E", E);
  require_finite(lo_name, lo);
  require_finite(hi_name, hi);
  if (!(hi > lo))
    throw InputError(hi_name, std::string("> ") + lo_name + " = " + format_number(lo),
                     format_number(hi));
  if (n < 2) throw InputError("n", ">= 2", std::to_string(n));
}

}  // namespace analysis_detail

double apex_speed(const StepModel& model, double y, double E) {
  require_finite("y", y);
  require_finite("E", E);
  double potential = model.mass() * model.gravity() * y;
  if (E < potential)
    throw InputError(
        "E", ">= m g y = " + format_number(potential) + " (energy level too low for the height)",
        format_number(E));
  return std::sqrt(2 * (E - potential) / model.mass());
}

ApexMapResult apex_map(const StepModel& model, StepData& data, double y, double E,
                       const StepCommand& command, const Terrain& terrain) {
  analysis_detail::check_command(command);
  apex_speed(model, y, E);  // InputError when the energy level is too low for the height
  ApexMapResult out = analysis_detail::try_apex_map(model, data, y, E, command, terrain);
  if (out.failure == Failure::apex_below_touchdown)
    throw InputError("y", "above the touchdown height (leg placed at alpha)", format_number(y));
  return out;
}

}  // namespace hoplab
