#include "hoplab/analysis/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "hoplab/analysis/model_identity.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "sweep_cell.hpp"

namespace hoplab {
namespace {

using sweep_cell::cell_index;
using sweep_cell::CellIndex;

void check_list(const char* name, const std::vector<double>& values, const Rule& rule) {
  if (values.empty()) throw InputError(name, "a non-empty list", "an empty one");
  for (std::size_t i = 0; i < values.size(); ++i)
    rule.check(std::string(name) + "[" + std::to_string(i + 1) + "]", values[i]);
}

void check_spec(const SweepSpec& spec) {
  if (spec.variants.empty()) throw InputError("model", "a hopping model", "none");
  for (const SweepVariant& variant : spec.variants)
    if (!variant.model) throw InputError("model", "a hopping model", "null");
  check_list("alpha", spec.alpha, rules::angle_of_attack());
  check_list("k", spec.k, rules::stiffness());
  check_list("E", spec.E, Rule::positive());
  if (!std::isfinite(spec.y_min) || !std::isfinite(spec.y_max) || spec.y_min >= spec.y_max)
    throw InputError("y", "an ascending range of finite heights (m)",
                     "[" + format_number(spec.y_min) + ", " + format_number(spec.y_max) + "]");
  if (spec.n_heights < 2)
    throw InputError("y", "at least 2 heights", std::to_string(spec.n_heights));
  if (spec.max_iterations < 1)
    throw InputError("max_iterations", ">= 1", std::to_string(spec.max_iterations));
  if (!(spec.basin_tolerance >= kMinBasinTolerance) || !std::isfinite(spec.basin_tolerance))
    throw InputError(
        "basin_tolerance",
        ">= 1e-12 and finite (m; heights resolve to about 1e-16 m in double precision)",
        format_number(spec.basin_tolerance));
  // In doubles: the product of four list lengths can overflow std::size_t.
  const double cells = double(spec.variants.size()) * double(spec.alpha.size()) *
                       double(spec.k.size()) * double(spec.E.size());
  if (cells > double(kMaxSweepCells)) {
    char count[64];
    std::snprintf(count, sizeof count, "%.0f", cells);
    throw InputError("alpha x k x E", "at most " + std::to_string(kMaxSweepCells) + " cells",
                     std::string(count) + " (" + std::to_string(spec.variants.size()) +
                         " models x " + std::to_string(spec.alpha.size()) + " x " +
                         std::to_string(spec.k.size()) + " x " + std::to_string(spec.E.size()) +
                         ")");
  }
}

nlohmann::json sweep_identity(const SweepSpec& spec, const Terrain& terrain) {
  nlohmann::json variants = nlohmann::json::array();
  for (const SweepVariant& v : spec.variants)
    variants.push_back({{"label", v.label}, {"model", model_identity(*v.model)}});
  return {{"study", spec.basins ? "sweep" : "stability map"},
          {"variant_column", spec.variant_column},
          {"variants", variants},
          {"alpha", spec.alpha},
          {"k", spec.k},
          {"E", spec.E},
          {"y", {spec.y_min, spec.y_max, spec.n_heights}},
          {"max_iterations", spec.basins ? spec.max_iterations : 0},
          {"basin_tolerance", spec.basins ? spec.basin_tolerance : 0.0},
          {"terrain", terrain_identity(terrain)}};
}

}  // namespace

Study sweep_study(const SweepSpec& spec, const Terrain& terrain) {
  check_spec(spec);
  auto shared = std::make_shared<const SweepSpec>(spec);
  Study study;
  study.cells = spec.variants.size() * spec.alpha.size() * spec.k.size() * spec.E.size();
  if (!spec.variant_column.empty()) study.key_columns.push_back(spec.variant_column);
  study.key_columns.insert(study.key_columns.end(), {"alpha", "k", "E"});
  study.key_units.assign(study.key_columns.size() - 3, "");
  study.key_units.insert(study.key_units.end(), {"rad", "N/m", "J"});
  study.key = [shared](std::size_t cell) {
    const CellIndex c = cell_index(*shared, cell);
    std::vector<double> key;
    if (!shared->variant_column.empty()) key.push_back(shared->variants[c.variant].label);
    key.insert(key.end(), {shared->alpha[c.alpha], shared->k[c.k], shared->E[c.E]});
    return key;
  };
  study.value_columns = {"y", "vx", "slope", "stable"};
  study.value_units = {"m", "m/s", "", ""};
  if (spec.basins) {
    study.value_columns.insert(study.value_columns.end(),
                               {"basin_lower", "basin_upper", "basin_measure"});
    study.value_units.insert(study.value_units.end(), {"m", "m", "m"});
  }
  study.value_columns.push_back("n_fixed");
  study.value_units.push_back("");
  study.make_worker = [shared, &terrain] {
    return std::make_unique<sweep_cell::SweepWorker>(shared, terrain);
  };
  study.advance = [shared](std::size_t cell, const std::vector<StageOutputs>& stages) {
    return sweep_cell::advance_sweep_cell(*shared, cell, stages);
  };
  study.thread_safe = terrain.thread_safe();
  for (const SweepVariant& variant : spec.variants)
    study.thread_safe = study.thread_safe && variant.model->thread_safe();
  study.identity = sweep_identity(spec, terrain);
  return study;
}

Trace sweep_trace(const SweepSpec& spec, const Study& study, const StudyResult& result) {
  Trace trace = study_trace(study, result);
  nlohmann::json models = nlohmann::json::array();
  for (const SweepVariant& variant : spec.variants) models.push_back(variant.model->parameters());
  trace.metadata()["model"] = spec.variants.size() == 1 ? models.front() : models;
  return trace;
}

}  // namespace hoplab
