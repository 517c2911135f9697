// hop.slip: the SLIP model (src/slip) with the shared model methods (model_binding.hpp).
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/model_binding.hpp"
#include "hoplab/lua/spring_options.hpp"
#include "hoplab/slip/slip_model.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kSlipClass = "hop.Slip";

int slip_new(lua_State* L) {
  Options options(L, 1, true);
  SlipParams params;
  params.m = options.number("m", params.m);
  params.spring = read_spring_law(options);
  params.l0 = options.number("l0", params.l0);
  params.g = options.number("g", params.g);
  params.stance = read_stance_settings(options);
  params.edge = read_edge_rule(options);
  options.finish();
  push_model(L, std::make_unique<HybridModel>(slip_model(params)), kSlipClass);
  return 1;
}

}  // namespace

void open_slip(lua_State* L, int hop) {
  define_model_class(L, kSlipClass, "slip",
                     {"hop.Slip",
                      "spring-loaded inverted pendulum: point mass m on a massless "
                      "spring leg (rest length l0, stiffness k)"});
  set_function(
      L, hop, "slip", protected_function<slip_new>,
      {"hop.slip{m=5.4, k=4000, l0=0.30, g=9.81, spring=\"linear\"|\"rectified\", "
       "c_rot=, s_seg=0.2, integrator=\"odeint\"|\"cvode\", rtol=, atol=, foot_radius=1e-3, "
       "edge_contact=\"fail\"|\"allow\"} -> model",
       "the SLIP model (paper sec. II.A); rectified: knee torsion spring, eq. 13-14"});
}

}  // namespace hoplab::lua
