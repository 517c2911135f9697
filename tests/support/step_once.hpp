#pragma once
// One step of a model in a workspace of its own (StepModel::make_data), for tests that step a
// model once, e.g. a temporary made for the call.
#include "hoplab/model/step_model.hpp"

namespace hoplab::test {

inline StepResult step_once(const StepModel& model, const Apex& start, const StepCommand& command,
                            const Terrain& terrain, StepRecorder* recorder = nullptr) {
  return model.step(*model.make_data(), start, command, terrain, recorder);
}

}  // namespace hoplab::test
