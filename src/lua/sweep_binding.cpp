// hop.sweep: fixed points and basins over lists of alpha, k and E (analysis/sweep.hpp) as a
// study of the cell engine.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bindings.hpp"
#include "column_docs.hpp"
#include "hoplab/analysis/sweep.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "model_binding.hpp"
#include "study_call.hpp"
#include "terrain_arg.hpp"

namespace hoplab::lua {
namespace {

const FunctionSpec& sweep_spec() {
  static const std::vector<Param> params = [] {
    std::vector<Param> p = {
        value("model", "hopping model", Param::kRequired, "the model swept"),
        value("alpha", "number | list (rad)", Param::kRequired, "angles of attack"),
        value("k", "number | list (N/m)", "the model's", "leg stiffnesses"),
        value("E", "number | list (J)", Param::kRequired, "energy levels"),
        numbers("y", "m", "hop.range(l0 cos(alpha), E / (m g), 200)",
                "apex heights scanned, evenly spaced (hop.range)"),
        value("knee", "\"forward\" | \"backward\" | list", "the model's",
              "knee directions (SLIPic models only); adds a knee column"),
        boolean("basins", "true", "false: fixed points only (no basin columns; much faster)"),
        integer("max_iterations", "1000", "basin: iterations for an apex to return",
                Rule::whole(1, 1e6)),
        number("basin_tolerance", "m", "1e-9",
               "basin edges are bisected to this (heights resolve to about 1e-16 m in double "
               "precision, so no bisection goes below 1e-12 m)",
               Rule::at_least(kMinBasinTolerance)),
        terrain_param("the model's (flat at 0)", "the ground")};
    for (Param& engine : study_params()) p.push_back(engine);
    return p;
  }();
  static const FunctionSpec spec{
      "hop.sweep",
      "fixed points and basins of every (knee, alpha, k, E) cell (paper Fig. 3), through the "
      "cell engine: every core, MPI ranks under mpirun, checkpoints; the result is the same for "
      "any number of workers or ranks, and Ctrl-C keeps the cells done",
      params,
      CallShape::options,
      "a hop.Trace with one row per cell and fixed point (sidecar: complete, cells_done, "
      "cells_total, cells_failed), and the list of failed cells",
      &study_failure_fields(),
      &sweep_trace_columns(),
      "tr = hop.sweep{model = hop.slipic{}, alpha = hop.range(hop.deg(9), hop.deg(15), 7),\n"
      "               E = 35, knee = {\"forward\", \"backward\"}}\ntr:csv(\"sweep.csv\")"};
  return spec;
}

// A number or a list of numbers; `fallback` when nil and given.
// y = hop.range(y_min, y_max, n): ascending, evenly spaced heights.
void read_heights(Options& options, SweepSpec& spec) {
  std::vector<double> y = options.numbers("y");
  const std::string shown = y.empty() ? "{}"
                                      : "{" + format_number(y.front()) + ", ..., " +
                                            format_number(y.back()) + "} (" +
                                            std::to_string(y.size()) + " values)";
  if (y.size() < 2 || !(y.back() > y.front()))
    throw InputError("y", "at least 2 ascending heights (hop.range(y_min, y_max, n))", shown);
  const double spacing = (y.back() - y.front()) / static_cast<double>(y.size() - 1);
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::abs(y[i] - (y.front() + spacing * static_cast<double>(i))) > 1e-9 * spacing)
      throw InputError("y", "evenly spaced ascending heights (hop.range(y_min, y_max, n))", shown);
  spec.y_min = y.front();
  spec.y_max = y.back();
  spec.n_heights = static_cast<int>(y.size());
}

// knee = {"forward", "backward"}: one SLIPic per knee direction, labelled 0 and 1.
std::vector<std::unique_ptr<StepModel>> read_knees(Options& options, const StepModel& model) {
  lua_State* L = options.state();
  std::vector<std::unique_ptr<StepModel>> models;
  const int type = options.push("knee");
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return models;
  }
  const SlipicParams* slipic = slipic_params(model);
  if (!slipic)
    throw InputError("knee", "used with a SLIPic model (hop.slipic)",
                     "a " + model.name() + " model");
  if (type == LUA_TSTRING) {
    lua_createtable(L, 1, 0);
    lua_insert(L, -2);
    lua_rawseti(L, -2, 1);
  } else if (type != LUA_TTABLE) {
    throw InputError("knee", "a list of \"forward\" and \"backward\"", describe_value(L, -1));
  }
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, -1));
  if (count == 0) throw InputError("knee", "a non-empty list", "an empty one");
  for (lua_Integer i = 1; i <= count; ++i) {
    lua_rawgeti(L, -1, i);
    std::string name = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
    if (name != "forward" && name != "backward")
      throw InputError("knee[" + std::to_string(i) + "]", "\"forward\" or \"backward\"",
                       describe_value(L, -1));
    lua_pop(L, 1);
    SlipicParams params = *slipic;
    params.leg.knee = knee_from_name(name);
    models.push_back(std::make_unique<HybridModel>(slipic_model(params)));
  }
  lua_pop(L, 1);
  return models;
}

// Every height from the lowest touchdown to the highest apex the largest energy allows.
void default_heights(SweepSpec& spec, const StepModel& model) {
  double widest = 0;
  for (double alpha : spec.alpha) widest = std::max(widest, std::abs(alpha));
  spec.y_min = model.touchdown_length() * std::cos(std::min(widest, M_PI / 2));
  spec.y_max = *std::max_element(spec.E.begin(), spec.E.end()) / (model.mass() * model.gravity());
  spec.n_heights = 200;
}

int sweep(lua_State* L) {
  Options options(L, 1, sweep_spec());
  options.push("model");
  const int model_index = lua_gettop(L);
  const StepModel& model = *check_model(L, model_index, "model").model;
  SweepSpec spec;
  spec.alpha = number_or_list(options, "alpha");
  spec.k = number_or_list(options, "k", model.stiffness());
  spec.E = number_or_list(options, "E");
  if (options.has("y"))
    read_heights(options, spec);
  else
    default_heights(spec, model);
  std::vector<std::unique_ptr<StepModel>> knees = read_knees(options, model);
  if (knees.empty()) {
    spec.variants.push_back({&model, 0.0});
  } else {
    spec.variant_column = "knee";
    for (const auto& knee_model : knees) {
      const Knee knee = slipic_params(*knee_model)->leg.knee;
      spec.variants.push_back({knee_model.get(), knee == Knee::forward ? 0.0 : 1.0});
    }
  }
  spec.basins = options.boolean("basins");
  spec.max_iterations = options.integer("max_iterations");
  spec.basin_tolerance = options.number("basin_tolerance");
  StudyCall call = read_study_call(options);
  push_model_terrain(L, model_index);
  auto terrain = read_terrain_option(options, lua_gettop(L));
  options.finish();
  const Study study = sweep_study(spec, *terrain);
  return run_study_call(L, options, study, std::move(call), [&](const StudyResult& result) {
    return sweep_trace(spec, study, result);
  });
}

}  // namespace

void open_sweep(lua_State* L, int hop) {
  set_function(L, hop, "sweep", protected_function<sweep>, sweep_spec());
}

}  // namespace hoplab::lua
