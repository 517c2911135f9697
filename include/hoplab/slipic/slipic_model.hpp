#pragma once
// SLIPic as a StepModel (paper sec. II.G): the SLIP hybrid step (slip/hybrid_step.hpp) whose
// touchdown reset is the leg's impact map and the pre-compression (impact_compensation.hpp).
// Stance with rest length l0+, lift-off when the leg is back at l0+. Conservative: the apex
// energy changes by the commanded dE alone. Holds its integrator workspace (clone() per thread).
#include <memory>

#include "hoplab/model/step_model.hpp"
#include "hoplab/slip/hybrid_step.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

class SlipicModel final : public StepModel {
 public:
  explicit SlipicModel(const SlipicParams& params = {});  // validates; throws InputError
  SlipicModel(const SlipicModel& other);
  SlipicModel& operator=(const SlipicModel&) = delete;

  // One apex-to-apex step; command.k is the stance stiffness (and sets dl), command.dE the extra
  // pre-compression energy. StepResult: dl, loss (J) and l0_stance = l0+. Throws
  // InputError(...) for non-finite input, vx < 0, alpha outside (-pi/2, pi/2),
  // k <= 0, dE < -loss, or a rectified l0+ >= 2 s_seg.
  StepResult step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                  StepRecorder* recorder = nullptr) override;
  std::unique_ptr<StepModel> clone() const override;

  double mass() const override { return system_.m; }
  double gravity() const override { return params_.g; }
  double stiffness() const override { return stiffness_; }
  double touchdown_length() const override { return params_.l0; }
  std::string name() const override { return "slipic"; }
  // The SLIP columns; E_kin is the CoG's kinetic energy, E_spring includes the pre-compression
  // (at touchdown a pre-impact flight row and a post-impact stance row share the time).
  std::vector<std::string> trajectory_columns() const override;
  nlohmann::json parameters() const override { return to_json(params_); }

  const SlipicParams& params() const { return params_; }

 private:
  SlipicParams params_;
  double stiffness_;
  HybridSystem system_;
  std::unique_ptr<StanceIntegrator> stance_;
};

}  // namespace hoplab
