#pragma once
// Runs a StepModel for a number of apex-to-apex steps, recording a Trace, stopping at the first
// failure (the trace up to it is kept).
#include <functional>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

struct TrajectoryResult {
  Trace trace;
  std::vector<StepResult> steps;  // one per attempted step; the last one failed when !ok
  bool ok = true;
  Failure failure = Failure::none;
  std::string detail;
};

// hop counts from 1; the command of each hop may depend on its start apex (dead-beat control).
using CommandLaw = std::function<StepCommand(int hop, const Apex& apex)>;
using AlphaLaw = std::function<double(int hop, const Apex& apex)>;

// Rows every dt (s) and exactly at each apex, touchdown and lift-off; trace metadata "model"
// holds model.parameters(). Throws InputError for bad input (steps < 1, dt <= 0, ...).
TrajectoryResult run_trajectory(StepModel& model, const Apex& start, const CommandLaw& command,
                                int steps, const Terrain& terrain, double dt);
TrajectoryResult run_trajectory(StepModel& model, const Apex& start, const AlphaLaw& alpha,
                                int steps, const Terrain& terrain, double dt);

}  // namespace hoplab
