#include "hoplab/model/trajectory.hpp"

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {

TrajectoryResult run_trajectory(StepModel& model, const Apex& start, const CommandLaw& command,
                                int steps, const Terrain& terrain, double dt) {
  if (steps < 1) throw InputError("steps", ">= 1", std::to_string(steps));
  require_positive("dt", dt);
  TrajectoryResult out{Trace(model.trajectory_columns()), {}, true, Failure::none, {}};
  out.trace.metadata()["model"] = model.parameters();
  StepRecorder recorder{&out.trace, dt, 0.0, true};
  Apex apex = start;
  for (int hop = 1; hop <= steps; ++hop) {
    poll_interrupt();
    StepResult step = model.step(apex, command(hop, apex), terrain, &recorder);
    out.steps.push_back(step);
    if (!step.ok) {
      out.ok = false;
      out.failure = step.failure;
      out.detail = "hop " + std::to_string(hop) + ": " + step.detail;
      break;
    }
    recorder.t_offset += step.flight_time + step.stance_time;
    recorder.include_start = false;
    apex = step.apex;
  }
  return out;
}

TrajectoryResult run_trajectory(StepModel& model, const Apex& start, const AlphaLaw& alpha,
                                int steps, const Terrain& terrain, double dt) {
  CommandLaw command = [&](int hop, const Apex& apex) {
    StepCommand c;
    c.alpha = alpha(hop, apex);
    return c;
  };
  return run_trajectory(model, start, command, steps, terrain, dt);
}

}  // namespace hoplab
