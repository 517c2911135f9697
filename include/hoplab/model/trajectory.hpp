#pragma once
// Runs a StepModel for a number of apex-to-apex steps, recording a Trace. A run never loses its
// hops: a physical failure, a command that cannot be given (a planner without a plan, a command
// law that fails), bad input met at a later hop, and Ctrl-C all end it as a result with ok =
// false, the failure, its reason, the hop it happened in, every completed hop and every row.
#include <functional>
#include <stdexcept>
#include <string>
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
  std::string detail;  // "hop k: reason" when !ok
  int hop = 0;         // the hop that failed (from 1), 0 when ok
};

// hop counts from 1; the command of each hop may depend on its start apex (dead-beat control).
using CommandLaw = std::function<StepCommand(int hop, const Apex& apex)>;
using AlphaLaw = std::function<double(int hop, const Apex& apex)>;

// Thrown by a command law that cannot give a hop its command; the run ends with `failure`
// (infeasible for a planner, command_error otherwise) and the message as its reason.
class CommandFailure : public std::runtime_error {
 public:
  CommandFailure(Failure failure, const std::string& reason)
      : std::runtime_error(reason), failure_(failure) {}
  Failure failure() const { return failure_; }

 private:
  Failure failure_;
};

// What ends a run when its command law or a step throws: CommandFailure (its failure),
// Interrupted (interrupted), InputError (command_error: the hop's command, or the apex it reached,
// is out of range). Anything else is rethrown. Call from inside a catch block.
Failure failure_of_current_exception(std::string& reason);

// The largest trace a run may plan to record (bytes); runs estimate their rows before they start.
inline constexpr double kMaxTraceBytes = 2e9;
// Throws InputError naming `parameter` when `rows` rows of `columns` doubles would need more than
// kMaxTraceBytes, with the size they would need.
void check_trace_size(const char* parameter, double rows, std::size_t columns);
// A generous estimate of one hop's duration (s) from an apex at height y: the fall from y + l0
// and back, and a half-period of the spring.
double hop_duration_estimate(double y, double l0, double g, double m, double k);

// Rows every dt (s) and exactly at each apex, touchdown and lift-off; trace metadata "model"
// holds model.parameters(). Throws InputError for bad input found before the first hop
// (steps < 1, dt outside [1e-6, 1] s, a trace too large, the start apex).
TrajectoryResult run_trajectory(const StepModel& model, StepData& data, const Apex& start,
                                const CommandLaw& command, int steps, const Terrain& terrain,
                                double dt);
TrajectoryResult run_trajectory(const StepModel& model, StepData& data, const Apex& start,
                                const AlphaLaw& alpha, int steps, const Terrain& terrain,
                                double dt);

}  // namespace hoplab
