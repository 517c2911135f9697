#include "hoplab/model/step_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {
namespace {

struct FailureEntry {
  Failure failure;
  const char* name;
  const char* text;
};

// Every failure's name (the Lua `failure` field) and the reason it reports.
constexpr FailureEntry kFailures[] = {
    {Failure::none, "none", ""},
    {Failure::fall, "fall", "the CoG reached the contact height during stance"},
    {Failure::no_touchdown, "no_touchdown",
     "the foot did not meet the terrain within the flight horizon"},
    {Failure::no_liftoff, "no_liftoff",
     "the leg did not return to rest length within the stance horizon"},
    {Failure::reversal, "reversal", "the forward speed turned negative during stance"},
    {Failure::apex_below_touchdown, "apex_below_touchdown",
     "the apex is too low to place the leg at alpha"},
    {Failure::no_apex, "no_apex", "lift-off with a downward velocity: there is no next apex"},
    {Failure::diverged, "diverged", "the stance integration diverged"},
    {Failure::edge_contact, "edge_contact",
     "the foot touched down on a riser's face or within the foot radius of a step edge"},
    {Failure::in_gap, "in_gap", "the foot touched down inside a gap of the terrain"},
    {Failure::beyond_reach, "beyond_reach",
     "the stance rest length l0+ lies beyond the leg's reach"},
    {Failure::no_rest_length, "no_rest_length",
     "no stance rest length stores the impact loss and dE (the knee would pass stretched)"},
    {Failure::torque_saturated, "torque_saturated", "a joint torque demand exceeded its motor"},
    {Failure::infeasible, "infeasible", "the planner found no command for the hop"},
    {Failure::command_error, "command_error", "the hop's command could not be computed"},
    {Failure::interrupted, "interrupted", "interrupted (Ctrl-C)"},
};

const FailureEntry& entry(Failure failure) {
  for (const FailureEntry& e : kFailures)
    if (e.failure == failure) return e;
  return kFailures[0];
}

}  // namespace

template <>
const ParameterTable<StepCommand>& parameter_table<StepCommand>() {
  static const ParameterTable<StepCommand> table = {
      number_field(
          "alpha", &StepCommand::alpha, "rad", rules::angle_of_attack(),
          "angle of attack: the leg from the vertical at touchdown, + with the foot ahead"),
      optional_field("k", &StepCommand::k, "N/m", rules::stiffness(), "the model's",
                     "leg stiffness of this stance"),
      number_field("dE", &StepCommand::dE, "J", Rule::finite(),
                   "energy added through pre-compression (SLIPic)"),
  };
  return table;
}

void validate(const StepCommand& command) {
  check_fields(parameter_table<StepCommand>(), command);
}

void check_apex(const Apex& apex) {
  require_finite("x", apex.x);
  if (!(std::abs(apex.x) <= kMaxPosition))
    throw InputError("x", "within +-1e6 m (the models' absolute coordinates)",
                     format_number(apex.x));
  require_finite("y", apex.y);
  require_nonnegative("vx", apex.vx);
}

const char* failure_name(Failure failure) {
  return entry(failure).name;
}

const char* failure_text(Failure failure) {
  return entry(failure).text;
}

void StepData::throw_foreign(const char* model_name) {
  throw std::invalid_argument(std::string(model_name) +
                              ": step data made by another kind of model");
}

}  // namespace hoplab
