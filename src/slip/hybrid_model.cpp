#include "hoplab/slip/hybrid_model.hpp"

#include <stdexcept>

namespace hoplab {

HybridData::HybridData(StanceIntegratorKind kind)
    : kind(kind), stance(make_stance_integrator(kind)) {}

HybridModel::HybridModel(HybridModelSpec spec)
    : spec_(std::move(spec)), stiffness_(stiffness_at_rest(spec_.spring, spec_.system.l0)) {}

std::unique_ptr<StepData> HybridModel::make_data() const {
  return std::make_unique<HybridData>(spec_.integrator);
}

std::vector<std::string> HybridModel::trajectory_columns() const {
  return hybrid_trajectory_columns();
}

StepResult HybridModel::step(StepData& data, const Apex& start, const StepCommand& command,
                             const Terrain& terrain, StepRecorder* recorder) const {
  HybridData& workspace = data.as<HybridData>(spec_.name.c_str());
  if (workspace.kind != spec_.integrator)
    throw std::invalid_argument(spec_.name + ": step data made for another stance integrator");
  check_step_input(start, command);
  spec_.reset->check(command);
  return hybrid_step(spec_.system, *workspace.stance, start, command,
                     command.k.value_or(stiffness_), terrain, recorder, *spec_.reset);
}

}  // namespace hoplab
