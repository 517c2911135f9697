// hop.fit_leg, hop.leg_readouts, hop.leg_targets and hop.target_residual: the leg fitted to the
// paper's read-outs (fit/leg_fit.hpp) for scripts.
#include <cmath>
#include <cstdio>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/fit/leg_fit.hpp"
#include "hoplab/leg/presets.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/lua/values.hpp"
#include "hoplab/view/progress_bar.hpp"
#include "study_call.hpp"

namespace hoplab::lua {
namespace {

const std::vector<Param>& target_fields() {
  static const std::vector<Param> fields = {
      text("name", Param::kRequired, "a target of hop.leg_targets()"),
      number("paper", "the target's unit", "the catalogue's", "the value to reach"),
      number("tolerance", "the target's unit", "the catalogue's", "one residual's worth",
             Rule::positive())};
  return fields;
}

Param targets_param() {
  return value("targets", "list of names | {name=, paper=, tolerance=}",
               "every target of hop.leg_targets()",
               "the targets, by name, or with the paper value or tolerance changed");
}

// The options of ReadoutSetup, shared by hop.fit_leg and hop.leg_readouts.
std::vector<Param> setup_params(std::vector<Param> params) {
  params.push_back(choice("knee", "the leg's", {"forward", "backward"},
                          "knee of Fig. 2, 4 and 5 (the paper does not name it; Fig. 3c uses "
                          "the backward knee, as the paper)"));
  params.push_back(numbers("fig3c_alpha", "rad", "{-30 deg, 35 deg}",
                           "alpha range of the Fig. 3c scan", rules::angle_of_attack(), 2));
  params.push_back(integer("fig3c_n_alpha", "33", "alphas of the Fig. 3c scan (then refined)",
                           Rule::whole(2, 1000)));
  params.push_back(integer("fig3c_n_heights", "100", "apex heights per alpha in Fig. 3c",
                           Rule::whole(10, 10000)));
  params.push_back(number("dt", "s", "1e-4",
                          "ODE step of the Fig. 5 runs (the ODE leg takes 1e-6 s at least)",
                          Rule::closed(1e-6, 1e-3)));
  return params;
}

ReadoutSetup read_setup(Options& options, const LegParams& leg) {
  ReadoutSetup setup;
  setup.knee = options.has("knee") ? knee_from_name(options.choice("knee")) : leg.knee;
  if (options.has("fig3c_alpha")) {
    std::vector<double> alpha = options.numbers("fig3c_alpha");
    setup.fig3c_alpha_min = alpha[0];
    setup.fig3c_alpha_max = alpha[1];
  }
  setup.fig3c_n_alpha = options.integer("fig3c_n_alpha");
  setup.fig3c_n_heights = options.integer("fig3c_n_heights");
  setup.sim_dt = options.number("dt");
  validate(setup);
  return setup;
}

// targets = {"fig2_alpha", {name = "fig2_l0_plus", tolerance = 0.002}, ...}
std::vector<LegTarget> read_targets(Options& options) {
  lua_State* L = options.state();
  if (options.push("targets") == LUA_TNIL) {
    lua_pop(L, 1);
    return paper_targets();
  }
  if (!lua_istable(L, -1))
    throw InputError("targets", "a list of target names or {name=, paper=, tolerance=}",
                     describe_value(L, -1));
  const int list = lua_gettop(L);
  std::vector<LegTarget> targets;
  const lua_Integer count = static_cast<lua_Integer>(lua_rawlen(L, list));
  for (lua_Integer i = 1; i <= count; ++i) {
    const std::string at = "targets[" + std::to_string(i) + "]";
    lua_rawgeti(L, list, i);
    if (lua_type(L, -1) == LUA_TSTRING) {
      targets.push_back(paper_target(lua_tostring(L, -1)));
    } else if (lua_istable(L, -1)) {
      Options entry(L, lua_gettop(L), target_fields(), at + ".");
      LegTarget t = paper_target(*entry.string("name"));
      t.paper = entry.optional_number("paper").value_or(t.paper);
      t.tolerance = entry.optional_number("tolerance").value_or(t.tolerance);
      entry.finish();
      targets.push_back(t);
    } else {
      throw InputError(at, "a target name or {name=, paper=, tolerance=}", describe_value(L, -1));
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  if (targets.empty()) throw InputError("targets", "a non-empty list", "an empty one");
  return targets;
}

const LegParams& read_start(Options& options, LegParams& storage, const char* key) {
  lua_State* L = options.state();
  if (options.push(key) == LUA_TNIL) {
    lua_pop(L, 1);
    storage = leg_preset("paper");
    return storage;
  }
  storage = check_leg(L, -1, key);
  lua_pop(L, 1);
  return storage;
}

void push_target(lua_State* L, const LegTarget& t) {
  set_string(L, "name", t.name);
  set_string(L, "figure", t.figure);
  set_string(L, "quantity", t.quantity);
  set_string(L, "unit", t.unit);
  set_string(L, "sense", target_sense_name(t.sense));
  set_number(L, "paper", t.paper);
  set_number(L, "tolerance", t.tolerance);
}

// ---- hop.fit_leg ---------------------------------------------------------------------------

const std::vector<Field>& fit_fields() {
  static const std::vector<Field> fields = {
      {"leg", "", "the fitted hop.Leg (the knee= knee)"},
      {"rows", "",
       "one per target: {name=, figure=, quantity=, unit=, sense=, paper=, tolerance=, start=, "
       "fitted=, residual=, met=, note=} (values SI)"},
      {"free", "",
       "one per coordinate: {name=, unit=, start=, fitted=, lower=, upper=, at_bound=}"},
      {"cost", "", "sum of squared residuals at the fitted leg"},
      {"start_cost", "", "the same at the start"},
      {"met", "", "targets within their tolerance"},
      {"evaluations", "", "legs evaluated"},
      {"seconds", "s", "wall time"},
      {"stop_reason", "", "why the optimiser stopped"},
      {"path", "", "with out=: the CSV written"}};
  return fields;
}

const FunctionSpec& fit_spec() {
  static const FunctionSpec spec{
      "hop.fit_leg",
      "fit the leg's masses, CoM positions, inertias and segment lengths (total mass fixed) to "
      "the paper's read-outs at once: bounded derivative-free least squares (NLopt) on the "
      "targets' residuals; prints the table of targets, fitted values and residuals",
      setup_params({
          value("start", "hop.Leg", "hop.leg{preset = \"paper\"}", "the leg the fit starts from"),
          targets_param(),
          strings("free", "every coordinate",
                  "the coordinates fitted: thigh.mass, shank.mass, thigh.length, shank.length, "
                  "thigh.com_fraction, shank.com_fraction, thigh.inertia_ratio, "
                  "shank.inertia_ratio"),
          value("bounds", "{[coordinate] = {lower, upper}}", "the physical ones",
                "bounds of free coordinates"),
          choice("method", "subplex", {"subplex", "bobyqa", "cobyla", "nelder_mead"},
                 "NLopt's derivative-free method"),
          integer("max_evaluations", "400", "legs evaluated at most", Rule::whole(1, 100000)),
          number("x_tolerance", "", "1e-4",
                 "stop when a step moves every coordinate less than this fraction of its bounds",
                 Rule::open(0, 1)),
          integer("restarts", "1", "new starts from the best point after convergence",
                  Rule::whole(0, 100)),
          number("initial_step", "", "0.1", "first step, as a fraction of the bounds",
                 Rule::open_closed(0, 1)),
          text("out", "none", "CSV file of the table (with a .json sidecar)"),
          boolean("quiet", "false", "do not print the table"),
          value("progress", "boolean", "on a terminal, after 1 s",
                "draw a progress bar on stderr (batch mode: only when true)"),
      }),
      CallShape::options,
      "the fitted leg, the table and the fit's figures",
      &fit_fields(),
      nullptr,
      "f = hop.fit_leg{targets = {\"fig2_alpha\", \"fig2_l0_plus\"},\n"
      "                free = {\"thigh.mass\", \"shank.mass\"}, max_evaluations = 40}\n"
      "print(f.leg:params().thigh.mass, f.cost)"};
  return spec;
}

LeastSquaresOptions read_fit_options(Options& options) {
  LeastSquaresOptions o;
  o.method = fit_method_from_name(options.choice("method"));
  o.max_evaluations = options.integer("max_evaluations");
  o.x_tolerance = options.number("x_tolerance");
  o.restarts = options.integer("restarts");
  o.initial_step = options.number("initial_step");
  return o;
}

std::map<std::string, std::pair<double, double>> read_bounds(Options& options) {
  std::vector<std::string> names;
  for (const LegCoordinate& c : leg_coordinates()) names.push_back(c.name);
  std::map<std::string, std::pair<double, double>> bounds;
  for (const auto& [name, values] : options.numbers_by_name("bounds", names, Rule::finite())) {
    if (values.size() != 2)
      throw InputError("bounds." + name, "a list {lower, upper}",
                       "a list of " + std::to_string(values.size()));
    bounds[name] = {values[0], values[1]};
  }
  return bounds;
}

void push_fit_rows(lua_State* L, const LegFitResult& result) {
  lua_createtable(L, static_cast<int>(result.rows.size()), 0);
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const LegFitRow& row = result.rows[i];
    lua_createtable(L, 0, 12);
    push_target(L, row.target);
    set_number(L, "start", row.start.value);
    set_number(L, "fitted", row.fitted.value);
    set_number(L, "residual", row.residual);
    set_boolean(L, "met", row.met);
    set_string(L, "note", row.fitted.note);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

void push_fit_parameters(lua_State* L, const LegFitResult& result) {
  lua_createtable(L, static_cast<int>(result.parameters.size()), 0);
  for (std::size_t i = 0; i < result.parameters.size(); ++i) {
    const LegFitParameter& p = result.parameters[i];
    lua_createtable(L, 0, 7);
    set_string(L, "name", p.coordinate.name);
    set_string(L, "unit", p.coordinate.unit);
    set_number(L, "start", p.start);
    set_number(L, "fitted", p.fitted);
    set_number(L, "lower", p.coordinate.lower);
    set_number(L, "upper", p.coordinate.upper);
    set_boolean(L, "at_bound", p.at_bound);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

void push_fit(lua_State* L, const LegFitResult& result) {
  lua_createtable(L, 0, 10);
  push_leg(L, result.leg);
  lua_setfield(L, -2, "leg");
  push_fit_rows(L, result);
  lua_setfield(L, -2, "rows");
  push_fit_parameters(L, result);
  lua_setfield(L, -2, "free");
  set_number(L, "cost", result.fit.cost);
  set_number(L, "start_cost", result.fit.start_cost);
  int met = 0;
  for (const LegFitRow& row : result.rows) met += row.met ? 1 : 0;
  set_integer(L, "met", met);
  set_integer(L, "evaluations", result.fit.evaluations);
  set_number(L, "seconds", result.seconds);
  set_string(L, "stop_reason", result.fit.stop_reason);
}

int fit_leg(lua_State* L) {
  Options options(L, 1, fit_spec(), true);
  LegFitSpec spec;
  read_start(options, spec.start, "start");
  spec.targets = read_targets(options);
  if (options.has("free"))
    spec.free = options.strings("free");
  else
    for (const LegCoordinate& c : leg_coordinates()) spec.free.push_back(c.name);
  spec.bounds = read_bounds(options);
  spec.setup = read_setup(options, spec.start);
  spec.options = read_fit_options(options);
  const std::optional<std::string> out = options.string("out");
  if (out && out->empty()) throw InputError("out", "a file name", "\"\"");
  const bool quiet = options.boolean("quiet");
  const ProgressBar::Mode progress = read_progress(options);
  options.finish();

  LegFitResult result;
  {
    ProgressBar bar("hop.fit_leg", progress);
    const std::size_t total = static_cast<std::size_t>(spec.options.max_evaluations);
    spec.options.on_evaluation = [&bar, total](const FitEvaluation& e) {
      bar.update(static_cast<std::size_t>(e.index), total);
    };
    result = hoplab::fit_leg(spec);
  }
  if (!quiet) {
    const std::string table = leg_fit_table(result);
    std::fwrite(table.data(), 1, table.size(), stdout);
    std::fflush(stdout);
  }
  push_fit(L, result);
  if (out) {
    RunContext& context = run_context(L);
    const std::string path = context.output_path(*out);
    nlohmann::json metadata = {
        {"call", {{"function", current_function_name(L)}, {"inputs", options.inputs()}}}};
    if (!context.params.empty()) metadata["script_params"] = context.params;
    write_leg_fit_csv(result, path, {context.command_line}, metadata);
    context.written.push_back(path);
    set_string(L, "path", path);
  }
  return 1;
}

// ---- hop.leg_readouts ----------------------------------------------------------------------

const std::vector<Field>& readout_fields() {
  static const std::vector<Field> fields = {
      {"[name]", "",
       "for each target: {value=, note=, paper=, tolerance=, sense=, residual=, met=} (SI)"}};
  return fields;
}

const FunctionSpec& readouts_spec() {
  static const FunctionSpec spec{
      "hop.leg_readouts",
      "the paper's read-outs computed for a leg (the values hop.fit_leg fits), with their "
      "residuals against the paper",
      setup_params(
          {value("leg", "hop.Leg", "hop.leg{preset = \"paper\"}", "the leg"), targets_param()}),
      CallShape::options,
      "a table by target name",
      &readout_fields(),
      nullptr,
      "r = hop.leg_readouts{targets = {\"fig2_alpha\", \"touchdown_loss\"}}\n"
      "print(hop.todeg(r.fig2_alpha.value), r.touchdown_loss.residual)"};
  return spec;
}

int leg_readouts_fn(lua_State* L) {
  Options options(L, 1, readouts_spec(), true);
  LegParams leg;
  read_start(options, leg, "leg");
  const std::vector<LegTarget> targets = read_targets(options);
  const ReadoutSetup setup = read_setup(options, leg);
  options.finish();
  std::vector<std::string> names;
  for (const LegTarget& t : targets) names.push_back(t.name);
  const std::vector<Readout> values = leg_readouts(leg, names, setup);
  lua_createtable(L, 0, static_cast<int>(targets.size()));
  for (std::size_t i = 0; i < targets.size(); ++i) {
    lua_createtable(L, 0, 9);
    push_target(L, targets[i]);
    set_number(L, "value", values[i].value);
    set_string(L, "note", values[i].note);
    const double r = target_residual(targets[i], values[i].value);
    set_number(L, "residual", r);
    set_boolean(L, "met", target_met(r));
    lua_setfield(L, -2, targets[i].name.c_str());
  }
  return 1;
}

// ---- hop.leg_targets, hop.target_residual --------------------------------------------------

const std::vector<Field>& target_list_fields() {
  static const std::vector<Field> fields = {
      {"name", "", "the target's name"},        {"figure", "", "where the paper shows it"},
      {"quantity", "", "what hoplab computes"}, {"unit", "", "SI unit of paper and tolerance"},
      {"sense", "", "\"=\", \">=\" or \"<=\""}, {"paper", "", "the paper's value"},
      {"tolerance", "", "one residual's worth"}};
  return fields;
}

const FunctionSpec& targets_spec() {
  static const FunctionSpec spec{"hop.leg_targets",
                                 "the paper's read-outs hoplab computes for a leg, with the "
                                 "paper's values and tolerances (SI)",
                                 {},
                                 CallShape::positional,
                                 "a list of targets",
                                 &target_list_fields(),
                                 nullptr,
                                 "for _, t in ipairs(hop.leg_targets()) do print(t.name, "
                                 "t.paper) end"};
  return spec;
}

int leg_targets_fn(lua_State* L) {
  Arguments(L, targets_spec());
  const auto& targets = paper_targets();
  lua_createtable(L, static_cast<int>(targets.size()), 0);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    lua_createtable(L, 0, 7);
    push_target(L, targets[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

const FunctionSpec& residual_spec() {
  static const FunctionSpec spec{
      "hop.target_residual",
      "the residual of a value against a target of hop.leg_targets(), in tolerances (a bound "
      "that holds gives 0), and whether it is within the tolerance",
      {text("name", Param::kRequired, "the target"),
       number("value", "the target's unit", Param::kRequired, "the value", Rule::any_number())},
      CallShape::positional,
      "residual, met",
      nullptr,
      nullptr,
      "print(hop.target_residual(\"fig2_alpha\", hop.deg(18.5)))"};
  return spec;
}

int target_residual_fn(lua_State* L) {
  Arguments args(L, residual_spec());
  const LegTarget& target = paper_target(args.string(1));
  const double r = target_residual(target, args.number(2));
  lua_pushnumber(L, r);
  lua_pushboolean(L, target_met(r));
  return 2;
}

}  // namespace

void open_fit(lua_State* L, int hop) {
  set_function(L, hop, "fit_leg", protected_function<fit_leg>, fit_spec());
  set_function(L, hop, "leg_readouts", protected_function<leg_readouts_fn>, readouts_spec());
  set_function(L, hop, "leg_targets", protected_function<leg_targets_fn>, targets_spec());
  set_function(L, hop, "target_residual", protected_function<target_residual_fn>, residual_spec());
}

}  // namespace hoplab::lua
