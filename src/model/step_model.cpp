#include "hoplab/model/step_model.hpp"

namespace hoplab {

const char* failure_name(Failure failure) {
  switch (failure) {
    case Failure::none:
      return "none";
    case Failure::fall:
      return "fall";
    case Failure::no_touchdown:
      return "no_touchdown";
    case Failure::no_liftoff:
      return "no_liftoff";
    case Failure::reversal:
      return "reversal";
    case Failure::apex_below_touchdown:
      return "apex_below_touchdown";
    case Failure::no_apex:
      return "no_apex";
    case Failure::diverged:
      return "diverged";
  }
  return "unknown";
}

}  // namespace hoplab
