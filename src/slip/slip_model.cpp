#include "hoplab/slip/slip_model.hpp"

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The stance starts with the touchdown velocity and the spring at rest length.
class IdentityReset final : public TouchdownReset {
 public:
  IdentityReset(const SpringLaw& spring, double l0) : spring_(spring), l0_(l0) {}
  void check(const StepCommand& command) const override {
    if (command.dE != 0)
      throw InputError("dE", "0 (plain SLIP has no pre-compression)", format_number(command.dE));
  }
  StanceStart reset(const EventState& touchdown, const StepCommand&, double k) const override {
    StanceStart s;
    s.vx = touchdown.vx;
    s.vy = touchdown.vy;
    s.spring = stance_spring(spring_, l0_, k);
    return s;
  }

 private:
  SpringLaw spring_;
  double l0_;
};

}  // namespace

HybridModel slip_model(const SlipParams& params) {
  validate(params);
  HybridModelSpec spec;
  spec.name = "slip";
  spec.system = hybrid_system(params);
  spec.spring = params.spring;
  spec.integrator = params.stance.integrator;
  spec.parameters = to_json(params);
  spec.reset = std::make_shared<IdentityReset>(params.spring, params.l0);
  return HybridModel(std::move(spec));
}

}  // namespace hoplab
