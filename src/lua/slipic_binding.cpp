// hop.slipic: SLIP with impact compensation (src/slipic) with the shared model methods.
#include "bindings.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "model_binding.hpp"
#include "spring_options.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kSlipicClass = "hop.Slipic";

const FunctionSpec& slipic_spec() {
  static const FunctionSpec spec = [] {
    FunctionSpec s{
        "hop.slipic",
        "SLIP with impact compensation (paper sec. II.G): the leg's impact map at touchdown "
        "(eq. 15), the loss put back as pre-compression (eq. 16-17)",
        {value("leg", "hop.Leg", "hop.leg{}", "the articulated leg (its mass is the model's)"),
         number("k", "N/m", "4000", "leg stiffness (the stiffness at rest when rectified)",
                Rule::positive()),
         number("l0", "m", "0.3", "touchdown length l0- (CoG to foot)", Rule::positive()),
         number("g", "m/s^2", "9.81", "gravity", Rule::positive()),
         number("reach_margin", "m", "0.005",
                "a dE > 0 is refused when l0+ comes closer than this to the stretched leg",
                Rule::nonnegative())},
        CallShape::options,
        "a hop.Slipic model (help(hop.slipic{}) lists its methods); steps report dl, loss and "
        "l0_stance = l0+",
        nullptr,
        nullptr,
        "s = hop.slipic{leg = hop.leg{knee = \"backward\"}}\n"
        "p = s:periodic_alpha{y = 0.5, vx = 2.5}"};
    for (Param& p : hybrid_model_params()) s.params.push_back(p);
    return s;
  }();
  return spec;
}

int slipic_new(lua_State* L) {
  Options options(L, 1, slipic_spec(), true);
  SlipicParams params;
  if (options.push("leg") != LUA_TNIL) params.leg = check_leg(L, -1, "leg");
  lua_pop(L, 1);
  read_hybrid_model_options(options, params);
  params.reach_margin = options.number("reach_margin");
  options.finish();
  push_model(L, std::make_unique<HybridModel>(slipic_model(params)), kSlipicClass, -1);
  return 1;
}

}  // namespace

void open_slipic(lua_State* L, int hop) {
  static const ClassSpec slipic_class{
      kSlipicClass,
      "SLIP with impact compensation: the leg's impact map at touchdown (eq. 15), the loss put "
      "back as pre-compression (eq. 16-17); l0 is the touchdown length l0-"};
  define_model_class(L, slipic_class, "slipic");
  set_function(L, hop, "slipic", protected_function<slipic_new>, slipic_spec());
}

}  // namespace hoplab::lua
