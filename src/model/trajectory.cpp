#include "hoplab/model/trajectory.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {

Failure failure_of_current_exception(std::string& reason) {
  try {
    throw;
  } catch (const CommandFailure& e) {
    reason = e.what();
    return e.failure();
  } catch (const Interrupted&) {
    reason = failure_text(Failure::interrupted);
    return Failure::interrupted;
  } catch (const InputError& e) {
    reason = e.what();
    return Failure::command_error;
  }
}

void check_trace_size(const char* parameter, double rows, std::size_t columns) {
  const double bytes = rows * static_cast<double>(columns) * sizeof(double);
  if (!(bytes <= kMaxTraceBytes))
    throw InputError(
        parameter,
        "large enough that the trace fits in " + format_number(kMaxTraceBytes / 1e9) + " GB",
        "a trace of about " + format_number(std::round(rows)) + " rows (" +
            format_number(std::round(bytes / 1e8) / 10) + " GB)");
}

double hop_duration_estimate(double y, double l0, double g, double m, double k) {
  return 2 * std::sqrt(2 * (std::abs(y) + l0) / g) + M_PI * std::sqrt(m / k);
}

namespace {

// The start apex as a trace row (flight, vy = 0, the leg hanging straight down at its touchdown
// length, as no angle was commanded; NaN for what an apex has no value of), for a run whose
// first hop fails before it records anything: its trace still shows where it was.
std::vector<double> start_row(const StepModel& model, const Apex& start) {
  const double m = model.mass(), E_kin = 0.5 * m * start.vx * start.vx;
  const double E_pot = m * model.gravity() * start.y, l = model.touchdown_length();
  std::vector<double> row;
  for (const std::string& name : model.trajectory_columns()) {
    const std::pair<const char*, double> known[] = {{"t", 0.0},
                                                    {"x", start.x},
                                                    {"y", start.y},
                                                    {"vx", start.vx},
                                                    {"vy", 0.0},
                                                    {"phase", 0.0},
                                                    {"foot_x", start.x},
                                                    {"foot_y", start.y - l},
                                                    {"l", l},
                                                    {"F_leg", 0.0},
                                                    {"E_kin", E_kin},
                                                    {"E_pot", E_pot},
                                                    {"E_spring", 0.0},
                                                    {"E_total", E_kin + E_pot}};
    double value = NAN;
    for (const auto& [column, v] : known)
      if (name == column) value = v;
    row.push_back(value);
  }
  return row;
}

}  // namespace

TrajectoryResult run_trajectory(const StepModel& model, StepData& data, const Apex& start,
                                const CommandLaw& command, int steps, const Terrain& terrain,
                                double dt) {
  if (steps < 1) throw InputError("steps", ">= 1", std::to_string(steps));
  require_finite("dt", dt);
  if (!(dt >= 1e-6 && dt <= 1)) throw InputError("dt", "in [1e-6, 1] s", format_number(dt));
  check_apex(start);
  const double hop = hop_duration_estimate(start.y, model.touchdown_length(), model.gravity(),
                                           model.mass(), model.stiffness());
  check_trace_size("dt", steps * (hop / dt + 8), model.trajectory_columns().size());
  TrajectoryResult out{Trace(model.trajectory_columns()), {}, true, Failure::none, {}, 0};
  out.trace.metadata()["model"] = model.parameters();
  StepRecorder recorder{&out.trace, dt, 0.0, true};
  Apex apex = start;
  for (int hop_number = 1; hop_number <= steps; ++hop_number) {
    StepResult step;
    try {
      poll_interrupt();
      const StepCommand hop_command = command(hop_number, apex);
      poll_interrupt();  // the command law (a planner) may have taken a while
      step = model.step(data, apex, hop_command, terrain, &recorder);
    } catch (...) {
      step.failure = failure_of_current_exception(step.detail);
    }
    out.steps.push_back(step);
    if (!step.ok) {
      if (out.trace.row_count() == 0) {
        const std::vector<double> row = start_row(model, start);
        out.trace.push(row.data(), row.size());
      }
      out.ok = false;
      out.failure = step.failure;
      out.detail = "hop " + std::to_string(hop_number) + ": " + step.detail;
      out.hop = hop_number;
      break;
    }
    recorder.t_offset += step.flight_time + step.stance_time;
    recorder.include_start = false;
    apex = step.apex;
  }
  return out;
}

TrajectoryResult run_trajectory(const StepModel& model, StepData& data, const Apex& start,
                                const AlphaLaw& alpha, int steps, const Terrain& terrain,
                                double dt) {
  CommandLaw command = [&](int hop, const Apex& apex) {
    StepCommand c;
    c.alpha = alpha(hop, apex);
    return c;
  };
  return run_trajectory(model, data, start, command, steps, terrain, dt);
}

}  // namespace hoplab
