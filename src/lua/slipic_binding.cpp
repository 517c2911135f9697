// hop.slipic: SLIP with impact compensation (src/slipic) with the shared model methods.
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/bindings.hpp"
#include "hoplab/lua/model_binding.hpp"
#include "hoplab/lua/spring_options.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kSlipicClass = "hop.Slipic";

int slipic_new(lua_State* L) {
  Options options(L, 1, true);
  SlipicParams params;
  if (options.push("leg") != LUA_TNIL) params.leg = check_leg(L, -1, "leg");
  lua_pop(L, 1);
  params.spring = read_spring_law(options);
  params.l0 = options.number("l0", params.l0);
  params.g = options.number("g", params.g);
  params.stance = read_stance_settings(options);
  params.edge = read_edge_rule(options);
  options.finish();
  push_model(L, std::make_unique<HybridModel>(slipic_model(params)), kSlipicClass);
  return 1;
}

}  // namespace

void open_slipic(lua_State* L, int hop) {
  define_model_class(L, kSlipicClass, "slipic",
                     {"hop.Slipic",
                      "SLIP with impact compensation: the leg's impact map at "
                      "touchdown (eq. 15), the loss put back as pre-compression "
                      "(eq. 16-17)"});
  set_function(
      L, hop, "slipic", protected_function<slipic_new>,
      {"hop.slipic{leg=hop.leg{}, k=4000, l0=0.30, g=9.81, spring=, c_rot=, s_seg=, "
       "integrator=, rtol=, atol=, foot_radius=1e-3, edge_contact=\"fail\"|\"allow\"} -> model",
       "SLIPic (paper sec. II.G); l0 is the touchdown length l0-, steps report dl, loss "
       "and l0_stance = l0+"});
}

}  // namespace hoplab::lua
