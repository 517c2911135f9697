#include "hoplab/sim/legsim_step_model.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {

LegSimStepModel::LegSimStepModel(const LegSimParams& params) : sim_(params) {}

std::unique_ptr<StepModel> LegSimStepModel::clone() const {
  return std::make_unique<LegSimStepModel>(sim_.params());
}

StepResult LegSimStepModel::step(const Apex& start, const StepCommand& command,
                                 const Terrain& terrain, StepRecorder* recorder) {
  LegSimResult run = sim_.run(
      start, [&command](int, const Apex&) { return command; }, 1, terrain);
  if (recorder && recorder->trace) {
    const Trace& rows = run.trace;
    std::vector<double> row(rows.column_count());
    for (std::size_t r = recorder->include_start ? 0 : 1; r < rows.row_count(); ++r) {
      for (std::size_t c = 0; c < row.size(); ++c) row[c] = rows.column(c)[r];
      row[0] += recorder->t_offset;  // column t
      recorder->trace->push(row);
    }
  }
  // Ctrl-C stops whatever analysis steps the model, not just this step.
  if (run.failure == Failure::interrupted) throw Interrupted();
  StepResult result = run.hops.empty() ? StepResult{} : run.hops.back().step;
  if (!run.ok) {
    result.ok = false;
    result.failure = run.failure;
    result.detail = run.detail;
  }
  return result;
}

}  // namespace hoplab
