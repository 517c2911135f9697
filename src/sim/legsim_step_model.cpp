#include "hoplab/sim/legsim_step_model.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

bool same_apex(const Apex& a, const Apex& b) {
  return a.x == b.x && a.y == b.y && a.vx == b.vx;
}

// The run's hop as a step result (its failure when the run failed).
StepResult step_of(const LegSimResult& run) {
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

void record_rows(const Trace& rows, StepRecorder* recorder) {
  if (!recorder || !recorder->trace) return;
  std::vector<double> row(rows.column_count());
  for (std::size_t r = recorder->include_start ? 0 : 1; r < rows.row_count(); ++r) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = rows.column(c)[r];
    row[0] += recorder->t_offset;  // column t
    recorder->trace->push(row);
  }
}

// The leg state to start a continuous step from `start` in `data` (a lead-in hop where
// needed), or nullptr with the lead-in's failure.
const LegRunState* running_state(LegSimData& data, const Apex& start, const StepCommand& command,
                                 const Terrain& terrain, StepResult& failure) {
  if (data.last && same_apex(data.last->apex, start)) return &*data.last;
  data.last.reset();
  LegSimResult lead_in = data.sim.run(
      start, [&command](int, const Apex&) { return command; }, 1, terrain);
  if (!lead_in.ok || !lead_in.end) {
    failure = step_of(lead_in);
    failure.detail = "the lead-in hop from this apex: " + failure.detail;
    return nullptr;
  }
  data.last = lead_in.end;
  return &*data.last;
}

}  // namespace

const char* return_map_name(LegReturnMap map) {
  return map == LegReturnMap::continuous ? "continuous" : "reset";
}

LegSimStepModel::LegSimStepModel(const LegSimParams& params, LegReturnMap map)
    : params_(params), map_(map) {
  validate(params_);
}

std::unique_ptr<StepData> LegSimStepModel::make_data() const {
  return std::make_unique<LegSimData>(params_);
}

nlohmann::json LegSimStepModel::parameters() const {
  nlohmann::json j = to_json(params_);
  j["return_map"] = return_map_name(map_);
  return j;
}

StepResult LegSimStepModel::step(StepData& data, const Apex& start, const StepCommand& command,
                                 const Terrain& terrain, StepRecorder* recorder) const {
  LegSimData& workspace = data.as<LegSimData>("legsim");
  const LegRunState* from = nullptr;
  if (map_ == LegReturnMap::continuous) {
    StepResult failure;
    from = running_state(workspace, start, command, terrain, failure);
    if (!from) return failure;
  }
  // `from` (in workspace.last) is read when the run starts; it is replaced only after it.
  LegSimResult run = workspace.sim.run(
      start, [&command](int, const Apex&) { return command; }, 1, terrain, from);
  record_rows(run.trace, recorder);
  workspace.last = run.ok ? run.end : std::nullopt;
  return step_of(run);
}

}  // namespace hoplab
