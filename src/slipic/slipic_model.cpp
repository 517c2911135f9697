#include "hoplab/slipic/slipic_model.hpp"

#include "hoplab/core/errors.hpp"
#include "hoplab/slipic/impact_compensation.hpp"

namespace hoplab {
namespace {

// Eq. 15-17: the impact map of the CoG velocity, and the pre-compression by loss + dE.
class ImpactCompensationReset final : public TouchdownReset {
 public:
  explicit ImpactCompensationReset(const SlipicParams& params) : params_(params) {}
  void check(const StepCommand& command) const override { require_finite("dE", command.dE); }
  StanceStart reset(const EventState& touchdown, const StepCommand& command,
                    double k) const override {
    const ImpactCompensation c = impact_compensation(params_, command.alpha, k,
                                                     Vec2(touchdown.vx, touchdown.vy), command.dE);
    StanceStart s;
    s.vx = c.v_plus.x();
    s.vy = c.v_plus.y();
    s.spring = c.spring;
    s.dl = c.dl;
    s.loss = c.loss;
    return s;
  }
  const SlipicParams& params() const { return params_; }

 private:
  SlipicParams params_;
};

}  // namespace

HybridModel slipic_model(const SlipicParams& params) {
  validate(params);
  const SlipParams slip = equivalent_slip(params);
  HybridModelSpec spec;
  spec.name = "slipic";
  spec.system = hybrid_system(slip);
  spec.spring = params.spring;
  spec.integrator = params.stance.integrator;
  spec.parameters = to_json(params);
  spec.reset = std::make_shared<ImpactCompensationReset>(params);
  return HybridModel(std::move(spec));
}

const SlipicParams* slipic_params(const StepModel& model) {
  const auto* hybrid = dynamic_cast<const HybridModel*>(&model);
  if (!hybrid) return nullptr;
  const auto* reset = dynamic_cast<const ImpactCompensationReset*>(&hybrid->reset());
  return reset ? &reset->params() : nullptr;
}

}  // namespace hoplab
