// hop.slip: the SLIP model (src/slip) with the shared model methods (model_binding.hpp).
#include "bindings.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "model_binding.hpp"
#include "spring_options.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kSlipClass = "hop.Slip";

const FunctionSpec& slip_spec() {
  static const FunctionSpec spec = [] {
    FunctionSpec s{
        "hop.slip",
        "the SLIP model (paper sec. II.A): a point mass on a massless spring leg",
        {number("m", "kg", "5.4", "body mass", Rule::positive()),
         number("k", "N/m", "4000", "leg stiffness (the stiffness at rest when rectified)",
                Rule::positive()),
         number("l0", "m", "0.3", "rest length of the leg (= touchdown length)", Rule::positive()),
         number("g", "m/s^2", "9.81", "gravity", Rule::positive())},
        CallShape::options,
        "a hop.Slip model (help(hop.slip{}) lists its methods)",
        nullptr,
        nullptr,
        "s = hop.slip{k = 5000}\nr = s:step{y = 0.5, vx = 2.5, alpha = hop.deg(24.3)}"};
    for (Param& p : hybrid_model_params()) s.params.push_back(p);
    return s;
  }();
  return spec;
}

int slip_new(lua_State* L) {
  Options options(L, 1, slip_spec(), true);
  SlipParams params;
  params.m = options.number("m");
  read_hybrid_model_options(options, params);
  options.finish();
  push_model(L, std::make_unique<HybridModel>(slip_model(params)), kSlipClass, -1);
  return 1;
}

}  // namespace

void open_slip(lua_State* L, int hop) {
  static const ClassSpec slip_class{
      kSlipClass,
      "spring-loaded inverted pendulum: point mass m on a massless spring leg (rest length l0, "
      "stiffness k)"};
  define_model_class(L, slip_class, "slip");
  set_function(L, hop, "slip", protected_function<slip_new>, slip_spec());
}

}  // namespace hoplab::lua
