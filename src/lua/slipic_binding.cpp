// hop.slipic: SLIP with impact compensation (src/slipic) with the shared model methods.
#include "bindings.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "model_binding.hpp"
#include "parameter_options.hpp"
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
        {
            value("leg", "hop.Leg", "hop.leg{}", "the articulated leg (its mass is the model's)"),
        },
        CallShape::options,
        "a hop.Slipic model (help(hop.slipic{}) lists its methods); steps report dl, loss and "
        "l0_stance = l0+",
        nullptr,
        nullptr,
        "s = hop.slipic{leg = hop.leg{knee = \"backward\"}}\n"
        "p = s:periodic_alpha{y = 0.5, vx = 2.5}"};
    for (Param& p : option_params(parameter_table<SlipicParams>())) s.params.push_back(p);
    s.params.push_back(terrain_param("0", "the default ground of every call"));
    return s;
  }();
  return spec;
}

int slipic_new(lua_State* L) {
  Options options(L, 1, slipic_spec(), true);
  SlipicParams params;
  if (options.push("leg") != LUA_TNIL) params.leg = check_leg(L, -1, "leg");
  lua_pop(L, 1);
  read_fields(options, parameter_table<SlipicParams>(), params);
  options.push("terrain");
  read_terrain(L, -1);  // checked now, kept as the model's default ground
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
