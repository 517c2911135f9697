#include "hoplab/analysis/periodic_scan.hpp"

#include <cmath>
#include <memory>

#include "hoplab/analysis/model_identity.hpp"
#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

void check_values(const char* name, const std::vector<double>& values, bool may_be_empty) {
  if (values.empty() && !may_be_empty) throw InputError(name, "a non-empty list", "an empty one");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError(std::string(name) + "[" + std::to_string(i + 1) + "]", "finite",
                       format_number(values[i]));
}

void check_spec(const PeriodicScanSpec& spec) {
  if (!spec.model) throw InputError("model", "a hopping model", "none");
  check_values("y", spec.y, false);
  check_values("vx", spec.vx, false);
  check_values(spec.solve_k ? "alpha" : "k", spec.at, !spec.solve_k);
  const char* range = spec.solve_k ? "k_min, k_max" : "alpha_min, alpha_max";
  if (!std::isfinite(spec.lo) || !std::isfinite(spec.hi) || spec.lo >= spec.hi)
    throw InputError(range, "an ascending range of finite values",
                     "[" + format_number(spec.lo) + ", " + format_number(spec.hi) + "]");
  if (spec.n < 2) throw InputError("n", ">= 2", std::to_string(spec.n));
  const double cells = double(spec.y.size()) * double(spec.vx.size()) *
                       double(std::max<std::size_t>(1, spec.at.size()));
  if (cells > 1e6)
    throw InputError("y x vx x " + std::string(spec.solve_k ? "alpha" : "k"),
                     "at most 1000000 cells", format_number(cells));
}

struct Cell {
  double y, vx;
  const double* at;  // null: the model's own k
};

Cell cell_of(const PeriodicScanSpec& spec, std::size_t index) {
  const std::size_t per_at = std::max<std::size_t>(1, spec.at.size());
  const std::size_t a = index % per_at;
  index /= per_at;
  return {spec.y[index / spec.vx.size()], spec.vx[index % spec.vx.size()],
          spec.at.empty() ? nullptr : &spec.at[a]};
}

class PeriodicWorker final : public CellWorker {
 public:
  PeriodicWorker(std::shared_ptr<const PeriodicScanSpec> spec, const Terrain& terrain)
      : spec_(std::move(spec)), terrain_(terrain), data_(spec_->model->make_data()) {}

  CellRows compute(std::size_t index) override {
    const PeriodicScanSpec& spec = *spec_;
    const Cell c = cell_of(spec, index);
    const Apex apex{0.0, c.y, c.vx};
    std::vector<PeriodicSolution> solutions;
    if (spec.solve_k) {
      solutions = periodic_k(*spec.model, *data_, apex, *c.at, spec.lo, spec.hi, terrain_, spec.n);
    } else {
      StepCommand base;
      if (c.at) base.k = *c.at;
      solutions =
          periodic_alpha(*spec.model, *data_, apex, spec.lo, spec.hi, terrain_, spec.n, base);
    }
    CellRows rows;
    const double count = static_cast<double>(solutions.size());
    if (solutions.empty()) rows.values = {NAN, NAN, NAN, 0.0};
    for (const PeriodicSolution& s : solutions) {
      rows.values.push_back(s.value);
      rows.values.push_back(s.slope);
      rows.values.push_back(s.stable ? 1.0 : 0.0);
      rows.values.push_back(count);
    }
    return rows;
  }

 private:
  std::shared_ptr<const PeriodicScanSpec> spec_;
  const Terrain& terrain_;
  std::unique_ptr<StepData> data_;  // the worker's workspace of the spec's model
};

}  // namespace

Study periodic_scan_study(const PeriodicScanSpec& spec, const Terrain& terrain) {
  check_spec(spec);
  auto shared = std::make_shared<const PeriodicScanSpec>(spec);
  const char* at_name = spec.solve_k ? "alpha" : "k";
  Study study;
  study.cells = spec.y.size() * spec.vx.size() * std::max<std::size_t>(1, spec.at.size());
  study.key_columns = {"y", "vx"};
  study.key_units = {"m", "m/s"};
  if (!spec.at.empty()) {
    study.key_columns.push_back(at_name);
    study.key_units.push_back(spec.solve_k ? "rad" : "N/m");
  }
  study.key = [shared](std::size_t index) {
    const Cell c = cell_of(*shared, index);
    std::vector<double> key = {c.y, c.vx};
    if (c.at) key.push_back(*c.at);
    return key;
  };
  study.value_columns = {spec.solve_k ? "k" : "alpha", "slope", "stable", "n_solutions"};
  study.value_units = {spec.solve_k ? "N/m" : "rad", "", "", ""};
  study.make_worker = [shared, &terrain] {
    return std::make_unique<PeriodicWorker>(shared, terrain);
  };
  study.thread_safe = terrain.thread_safe() && spec.model->thread_safe();
  study.identity = {{"study", spec.solve_k ? "periodic k" : "periodic alpha"},
                    {"model", model_identity(*spec.model)},
                    {"y", spec.y},
                    {"vx", spec.vx},
                    {at_name, spec.at},
                    {"range", {spec.lo, spec.hi, spec.n}},
                    {"terrain", terrain_identity(terrain)}};
  return study;
}

}  // namespace hoplab
