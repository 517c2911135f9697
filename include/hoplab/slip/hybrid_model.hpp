#pragma once
// One StepModel for every model of the hybrid step (hybrid_step.hpp): SLIP and SLIPic are this
// class with different touchdown resets, the identity (slip_model.hpp) or the leg's impact map
// and pre-compression (slipic/slipic_model.hpp). The model is const parameters; the stance
// integrator (its CVODE memory) lives in the data (HybridData), one per thread.
#include <memory>
#include <string>

#include "hoplab/model/step_model.hpp"
#include "hoplab/slip/hybrid_step.hpp"
#include "hoplab/slip/slip_params.hpp"
#include "hoplab/slip/spring_law.hpp"
#include "hoplab/slip/stance.hpp"

namespace hoplab {

struct HybridModelSpec {
  std::string name;     // "slip", "slipic"
  HybridSystem system;  // mass, gravity, touchdown length, tolerances
  SpringLaw spring;     // the model's spring law (its stiffness is the default k of a step)
  StanceIntegratorKind integrator = StanceIntegratorKind::odeint;
  nlohmann::json parameters;  // for sidecars and m:params()
  std::shared_ptr<const TouchdownReset> reset;
};

// The workspace of a HybridModel's steps: its stance integrator.
struct HybridData final : StepData {
  explicit HybridData(StanceIntegratorKind kind);
  StanceIntegratorKind kind;
  std::unique_ptr<StanceIntegrator> stance;
};

class HybridModel final : public StepModel {
 public:
  explicit HybridModel(HybridModelSpec spec);

  std::unique_ptr<StepData> make_data() const override;
  // One apex-to-apex step. Throws InputError(...) for non-finite input, vx < 0, alpha outside
  // (-pi/2, pi/2), k <= 0, or a command the reset refuses; std::invalid_argument for data that
  // is no HybridData of this model's integrator.
  StepResult step(StepData& data, const Apex& start, const StepCommand& command,
                  const Terrain& terrain, StepRecorder* recorder = nullptr) const override;

  double mass() const override { return spec_.system.m; }
  double gravity() const override { return spec_.system.g; }
  double stiffness() const override { return stiffness_; }
  double touchdown_length() const override { return spec_.system.l0; }
  std::string name() const override { return spec_.name; }
  // t, x, y, vx, vy, phase, foot_x, foot_y, l, F_leg, E_kin, E_pot, E_spring, E_total
  std::vector<std::string> trajectory_columns() const override;
  nlohmann::json parameters() const override { return spec_.parameters; }

  const TouchdownReset& reset() const { return *spec_.reset; }

 private:
  HybridModelSpec spec_;
  double stiffness_;
};

}  // namespace hoplab
