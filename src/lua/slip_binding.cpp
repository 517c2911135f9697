// hop.slip: the SLIP model (src/slip) with the shared model methods (model_binding.hpp).
#include "bindings.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "model_binding.hpp"
#include "parameter_options.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kSlipClass = "hop.Slip";

const FunctionSpec& slip_spec() {
  static const FunctionSpec spec = [] {
    FunctionSpec s{"hop.slip",
                   "the SLIP model (paper sec. II.A): a point mass on a massless spring leg",
                   option_params(parameter_table<SlipParams>()),
                   CallShape::options,
                   "a hop.Slip model (help(hop.slip{}) lists its methods)",
                   nullptr,
                   nullptr,
                   "s = hop.slip{k = 5000}\nr = s:step{y = 0.5, vx = 2.5, alpha = hop.deg(24.3)}"};
    s.params.push_back(terrain_param("0", "the default ground of every call"));
    return s;
  }();
  return spec;
}

int slip_new(lua_State* L) {
  Options options(L, 1, slip_spec(), true);
  SlipParams params;
  read_fields(options, parameter_table<SlipParams>(), params);
  options.push("terrain");
  read_terrain(L, -1);  // checked now, kept as the model's default ground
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
