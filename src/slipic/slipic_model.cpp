#include "hoplab/slipic/slipic_model.hpp"

#include "hoplab/core/errors.hpp"
#include "hoplab/slipic/impact_compensation.hpp"

namespace hoplab {

SlipicModel::SlipicModel(const SlipicParams& params) : params_(params) {
  validate(params_);
  const SlipParams slip = equivalent_slip(params_);
  stiffness_ = model_stiffness(slip);
  system_ = hybrid_system(slip);
  stance_ = make_stance_integrator(params_.integrator);
}

SlipicModel::SlipicModel(const SlipicModel& other)
    : params_(other.params_),
      stiffness_(other.stiffness_),
      system_(other.system_),
      stance_(other.stance_->clone()) {}

std::unique_ptr<StepModel> SlipicModel::clone() const {
  return std::make_unique<SlipicModel>(*this);
}

std::vector<std::string> SlipicModel::trajectory_columns() const {
  return hybrid_trajectory_columns();
}

StepResult SlipicModel::step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                             StepRecorder* recorder) {
  check_step_input(start, command);
  require_finite("dE", command.dE);
  const double k = command.k.value_or(stiffness_);
  // Eq. 15-17: impact map of the CoG velocity, pre-compression by loss + dE.
  auto compensate = [&](const EventState& touchdown) {
    ImpactCompensation c = impact_compensation(params_, command.alpha, k,
                                               Vec2(touchdown.vx, touchdown.vy), command.dE);
    StanceStart s;
    s.vx = c.v_plus.x();
    s.vy = c.v_plus.y();
    s.spring = c.spring;
    s.dl = c.dl;
    s.loss = c.loss;
    return s;
  };
  return hybrid_step(system_, *stance_, start, command.alpha, terrain, recorder, compensate);
}

}  // namespace hoplab
