#include "hoplab/slip/slip_model.hpp"

#include "hoplab/core/errors.hpp"
#include "hoplab/slip/hybrid_step.hpp"

namespace hoplab {

SlipModel::SlipModel(const SlipParams& params) : params_(params) {
  validate(params_);
  stiffness_ = model_stiffness(params_);
  system_ = hybrid_system(params_);
  stance_ = make_stance_integrator(params_.integrator);
}

SlipModel::SlipModel(const SlipModel& other)
    : params_(other.params_),
      stiffness_(other.stiffness_),
      system_(other.system_),
      stance_(other.stance_->clone()) {}

std::unique_ptr<StepModel> SlipModel::clone() const {
  return std::make_unique<SlipModel>(*this);
}

std::vector<std::string> SlipModel::trajectory_columns() const {
  return hybrid_trajectory_columns();
}

StepResult SlipModel::step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                           StepRecorder* recorder) {
  check_step_input(start, command);
  if (command.dE != 0)
    throw InputError("dE", "0 (plain SLIP has no pre-compression)", format_number(command.dE));
  const LegSpring spring = make_spring(params_, command.k.value_or(stiffness_));
  // The reset is the identity: the stance starts with the touchdown velocity at rest length.
  auto identity = [&](const EventState& touchdown) {
    StanceStart s;
    s.vx = touchdown.vx;
    s.vy = touchdown.vy;
    s.spring = spring;
    return s;
  };
  return hybrid_step(system_, *stance_, start, command.alpha, terrain, recorder, identity);
}

}  // namespace hoplab
