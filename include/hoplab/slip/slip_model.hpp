#pragma once
// The SLIP model as a StepModel: the hybrid step (hybrid_step.hpp) with the identity touchdown
// reset; stance integrated with events (odeint or CVODE per SlipParams::integrator). Holds its
// integrator workspace, so one object per thread (clone()).
#include <memory>

#include "hoplab/model/step_model.hpp"
#include "hoplab/slip/hybrid_step.hpp"
#include "hoplab/slip/slip_params.hpp"
#include "hoplab/slip/stance.hpp"

namespace hoplab {

class SlipModel final : public StepModel {
 public:
  explicit SlipModel(const SlipParams& params = {});  // validates; throws InputError
  SlipModel(const SlipModel& other);
  SlipModel& operator=(const SlipModel&) = delete;

  // One apex-to-apex step. Throws InputError(...) for non-finite input, vx < 0,
  // alpha outside (-pi/2, pi/2), k <= 0 or dE != 0 (plain SLIP has no pre-compression).
  StepResult step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                  StepRecorder* recorder = nullptr) override;
  std::unique_ptr<StepModel> clone() const override;

  double mass() const override { return params_.m; }
  double gravity() const override { return params_.g; }
  double stiffness() const override { return stiffness_; }
  double touchdown_length() const override { return params_.l0; }
  std::string name() const override { return "slip"; }
  // t, x, y, vx, vy, phase, foot_x, foot_y, l, F_leg, E_kin, E_pot, E_spring, E_total
  std::vector<std::string> trajectory_columns() const override;
  nlohmann::json parameters() const override { return to_json(params_); }

  const SlipParams& params() const { return params_; }

 private:
  SlipParams params_;
  double stiffness_;
  HybridSystem system_;
  std::unique_ptr<StanceIntegrator> stance_;
};

}  // namespace hoplab
