// hop.periodic_scan: m:periodic_alpha or m:periodic_k over lists of apexes (and of k or alpha),
// a study of the cell engine (analysis/periodic_scan.hpp).
#include <cmath>

#include "bindings.hpp"
#include "hoplab/analysis/periodic_scan.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "model_binding.hpp"
#include "study_call.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const std::vector<Field>& periodic_scan_columns() {
  static const std::vector<Field> columns = {
      {"y, vx", "m, m/s", "the apex of the cell"},
      {"k | alpha", "N/m | rad", "the cell's stiffness (solve = \"alpha\" with k =) or alpha"},
      {"alpha | k", "rad | N/m", "a solution (NaN in a cell without one)"},
      {"slope, stable", "", "its slope dy_{i+1}/dy_i and stability (1 or 0)"},
      {"n_solutions", "", "solutions in the cell"},
  };
  return columns;
}

const FunctionSpec& periodic_scan_spec() {
  static const std::vector<Param> params = [] {
    std::vector<Param> p = {
        value("model", "hopping model", Param::kRequired, "the model"),
        choice("solve", "alpha", {"alpha", "k"}, "what makes each apex periodic"),
        value("y", "number | list (m)", Param::kRequired, "apex heights"),
        value("vx", "number | list (m/s)", Param::kRequired, "apex speeds"),
        value("alpha", "number | list (rad)", "none", "solve = \"k\": angles of attack"),
        value("k", "number | list (N/m)", "the model's", "solve = \"alpha\": stiffnesses"),
        number("alpha_min", "rad", "1 deg", "solve = \"alpha\": smallest alpha searched"),
        number("alpha_max", "rad", "60 deg", "solve = \"alpha\": largest alpha searched"),
        number("k_min", "N/m", "k / 10", "solve = \"k\": smallest k searched", Rule::positive()),
        number("k_max", "N/m", "10 k", "solve = \"k\": largest k searched", Rule::positive()),
        integer("n", "64", "values scanned before refinement", Rule::whole(2, 1e6)),
        terrain_param("the model's (flat at 0)", "the ground")};
    for (Param& engine : study_params()) p.push_back(engine);
    return p;
  }();
  static const FunctionSpec spec{
      "hop.periodic_scan",
      "m:periodic_alpha or m:periodic_k for every (y, vx, k or alpha) cell, through the cell "
      "engine: every core, MPI ranks, checkpoints; the result is the same for any number of "
      "workers or ranks",
      params,
      CallShape::options,
      "a hop.Trace with one row per cell and solution, and the list of failed cells",
      &study_failure_fields(),
      &periodic_scan_columns(),
      "tr = hop.periodic_scan{model = hop.slip{}, y = 0.5, vx = hop.range(2, 3, 5)}"};
  return spec;
}

// The axes and the searched range of the scan, as the options give them.
PeriodicScanSpec read_scan(Options& options, const StepModel& model) {
  PeriodicScanSpec spec;
  spec.model = &model;
  spec.solve_k = options.choice("solve") == "k";
  spec.y = number_or_list(options, "y");
  spec.vx = number_or_list(options, "vx");
  if (spec.solve_k) {
    spec.at = number_or_list(options, "alpha");
    spec.lo = options.optional_number("k_min").value_or(model.stiffness() / 10);
    spec.hi = options.optional_number("k_max").value_or(model.stiffness() * 10);
  } else {
    if (options.has("k")) spec.at = number_or_list(options, "k");
    spec.lo = options.optional_number("alpha_min").value_or(M_PI / 180);
    spec.hi = options.optional_number("alpha_max").value_or(M_PI / 3);
  }
  const char* unused[] = {"k", "alpha", "alpha_min", "alpha_max", "k_min", "k_max"};
  for (const char* key : unused) {
    const bool for_k = std::string(key) == "alpha" || std::string(key).rfind("k_", 0) == 0;
    if (for_k != spec.solve_k && options.has(key))
      throw InputError(
          key, std::string("left out with solve = \"") + (spec.solve_k ? "k" : "alpha") + "\"",
          "given");
  }
  spec.n = options.integer("n");
  return spec;
}

int periodic_scan(lua_State* L) {
  Options options(L, 1, periodic_scan_spec());
  options.push("model");
  const int model_index = lua_gettop(L);
  const StepModel& model = *check_model(L, model_index, "model").model;
  const PeriodicScanSpec spec = read_scan(options, model);
  StudyCall call = read_study_call(options);
  push_model_terrain(L, model_index);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  options.finish();
  const Study study = periodic_scan_study(spec, *terrain);
  return run_study_call(L, options, study, std::move(call), [&](const StudyResult& result) {
    Trace trace = study_trace(study, result);
    trace.metadata()["model"] = model.parameters();
    return trace;
  });
}

}  // namespace

void open_periodic_scan(lua_State* L, int hop) {
  set_function(L, hop, "periodic_scan", protected_function<periodic_scan>, periodic_scan_spec());
}

}  // namespace hoplab::lua
