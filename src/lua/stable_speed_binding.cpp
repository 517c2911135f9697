// hop.largest_stable_speed: the fastest stable fixed point at each energy level over an alpha
// range (analysis/stable_speed.hpp, paper Fig. 3c), as a Trace.
#include <cmath>

#include "bindings.hpp"
#include "hoplab/analysis/stable_speed.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "model_binding.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const std::vector<Field>& stable_speed_columns() {
  static const std::vector<Field> columns = {
      {"E", "J", "the energy level"},
      {"vx", "m/s", "the largest stable apex speed (NaN: no stable fixed point)"},
      {"y", "m", "its apex height"},
      {"alpha", "rad", "its angle of attack"},
      {"slope", "", "its return-map slope dy_{i+1}/dy_i"},
      {"at_edge", "", "1 when alpha is an end of the range (a wider one may hold a faster one)"},
      {"stable_alphas", "", "scanned alphas with a stable fixed point"},
      {"alpha_lowest", "rad", "the lowest of them"},
      {"alpha_highest", "rad", "the highest of them"}};
  return columns;
}

const FunctionSpec& stable_speed_spec() {
  static const FunctionSpec spec{
      "hop.largest_stable_speed",
      "the largest stable apex speed at each energy level over an alpha range (paper Fig. 3c): "
      "the alpha scan is refined around its best value; a maximum at an end of the range is "
      "flagged",
      {value("model", "hopping model", Param::kRequired, "the model"),
       value("E", "number | list (J)", Param::kRequired, "energy levels, each > 0"),
       number("alpha_min", "rad", Param::kRequired, "lowest alpha scanned",
              rules::angle_of_attack()),
       number("alpha_max", "rad", Param::kRequired, "highest alpha scanned",
              rules::angle_of_attack()),
       integer("n_alpha", "31", "alphas scanned before refinement", Rule::whole(2, 100000)),
       numbers("y", "m", "hop.range(0.2, 1.0, 100)",
               "apex heights scanned at each alpha, evenly spaced (hop.range)"),
       integer("refinements", "3", "zoom rounds around the best alpha (each 8 times finer)",
               Rule::whole(0, 20)),
       number("k", "N/m", "the model's", "leg stiffness", Rule::positive()),
       terrain_param("the model's (flat at 0)", "the ground")},
      CallShape::options,
      "a hop.Trace with one row per energy level",
      nullptr,
      &stable_speed_columns(),
      "tr = hop.largest_stable_speed{model = hop.slipic{leg = hop.leg{knee = \"backward\"}},\n"
      "  E = {25, 35, 50}, alpha_min = hop.deg(-20), alpha_max = hop.deg(35)}\n"
      "print(tr:column(\"vx\")[1])"};
  return spec;
}

std::vector<double> read_energies(Options& options) {
  lua_State* L = options.state();
  const int type = options.push("E");
  std::vector<double> E;
  // An energy level is > 0 (issue 27: E <= 0 was accepted).
  if (type == LUA_TNUMBER)
    E.push_back(check_number(L, -1, "E", Rule::positive()));
  else if (type == LUA_TTABLE)
    E = check_number_list(L, -1, "E", Rule::positive());
  else
    throw InputError("E", "a number or a list of numbers (J)", describe_value(L, -1));
  lua_pop(L, 1);
  if (E.empty()) throw InputError("E", "a non-empty list", "an empty one");
  return E;
}

void read_heights(Options& options, StableSpeedSpec& spec) {
  if (!options.has("y")) {
    spec.y_min = 0.2;
    spec.y_max = 1.0;
    spec.n_heights = 100;
    return;
  }
  const std::vector<double> y = options.numbers("y");
  const bool ascending = y.size() >= 2 && y.back() > y.front();
  const double spacing = ascending ? (y.back() - y.front()) / static_cast<double>(y.size() - 1) : 0;
  bool even = ascending;
  for (std::size_t i = 0; even && i < y.size(); ++i)
    even = std::abs(y[i] - (y.front() + spacing * static_cast<double>(i))) <= 1e-9 * spacing;
  if (!even)
    throw InputError("y", "at least 2 evenly spaced ascending heights (hop.range(y_min, y_max, n))",
                     std::to_string(y.size()) + " values");
  spec.y_min = y.front();
  spec.y_max = y.back();
  spec.n_heights = static_cast<int>(y.size());
}

int largest_stable_speed_fn(lua_State* L) {
  Options options(L, 1, stable_speed_spec());
  options.push("model");
  const int model_index = lua_gettop(L);
  ModelObject& object = check_model(L, model_index, "model");
  const StepModel& model = *object.model;
  StableSpeedSpec spec;
  const std::vector<double> energies = read_energies(options);
  spec.alpha_min = options.number("alpha_min");
  spec.alpha_max = options.number("alpha_max");
  spec.n_alpha = options.integer("n_alpha");
  read_heights(options, spec);
  spec.refinements = options.integer("refinements");
  spec.k = options.optional_number("k");
  push_model_terrain(L, model_index);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  options.finish();
  options.inputs();  // read before a terrain function can change the options table

  std::vector<std::string> names, units;
  for (const Field& c : stable_speed_columns()) {
    names.push_back(c.name);
    units.push_back(c.unit);
  }
  Trace trace(names, units);
  for (double E : energies) {
    spec.E = E;
    const StableSpeed s = largest_stable_speed(model, *object.data, spec, *terrain);
    const double nan = NAN;
    trace.push({E, s.found ? s.point.vx : nan, s.found ? s.point.y : nan, s.alpha,
                s.found ? s.point.slope : nan, s.at_edge ? 1.0 : 0.0,
                static_cast<double>(s.stable_alphas), s.alpha_lowest, s.alpha_highest});
  }
  trace.metadata()["model"] = model.parameters();
  trace.metadata()["call"] = {{"function", current_function_name(L)}, {"inputs", options.inputs()}};
  push_trace(L, std::move(trace));
  return 1;
}

}  // namespace

void open_speeds(lua_State* L, int hop) {
  set_function(L, hop, "largest_stable_speed", protected_function<largest_stable_speed_fn>,
               stable_speed_spec());
}

}  // namespace hoplab::lua
