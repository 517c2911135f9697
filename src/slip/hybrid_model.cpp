#include "hoplab/slip/hybrid_model.hpp"

namespace hoplab {

HybridModel::HybridModel(HybridModelSpec spec)
    : spec_(std::move(spec)),
      stiffness_(stiffness_at_rest(spec_.spring, spec_.system.l0)),
      stance_(make_stance_integrator(spec_.integrator)) {}

HybridModel::HybridModel(const HybridModel& other)
    : spec_(other.spec_), stiffness_(other.stiffness_), stance_(other.stance_->clone()) {}

std::unique_ptr<StepModel> HybridModel::clone() const {
  return std::make_unique<HybridModel>(*this);
}

std::vector<std::string> HybridModel::trajectory_columns() const {
  return hybrid_trajectory_columns();
}

StepResult HybridModel::step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                             StepRecorder* recorder) {
  check_step_input(start, command);
  spec_.reset->check(command);
  return hybrid_step(spec_.system, *stance_, start, command, command.k.value_or(stiffness_),
                     terrain, recorder, *spec_.reset);
}

}  // namespace hoplab
