#include "hoplab/model/step_model.hpp"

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
};

const FailureEntry& entry(Failure failure) {
  for (const FailureEntry& e : kFailures)
    if (e.failure == failure) return e;
  return kFailures[0];
}

}  // namespace

const char* failure_name(Failure failure) {
  return entry(failure).name;
}

const char* failure_text(Failure failure) {
  return entry(failure).text;
}

}  // namespace hoplab
