#include "hoplab/analysis/viability_study.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hoplab/analysis/model_identity.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/raised_terrain.hpp"

namespace hoplab {
namespace {

// What every worker of a study shares: the problem and the ground of each disturbance.
struct Shared {
  ViabilityProblem problem;
  std::vector<std::shared_ptr<const Terrain>> grounds;
};

std::shared_ptr<const Shared> share(const ViabilityProblem& problem) {
  auto shared = std::make_shared<Shared>();
  shared->problem = problem;
  for (double d : problem.disturbances)
    shared->grounds.push_back(raised_terrain(problem.terrain, std::abs(d) <= 1e-12 ? 0.0 : d));
  return shared;
}

// One step; a command the model refuses from this apex is `refused`.
Transition transition(const StepModel& model, StepData& data, const Apex& start,
                      const StepCommand& command, const Terrain& ground) {
  Transition t;
  try {
    StepResult step = model.step(data, start, command, ground);
    t.failure = step.ok ? Failure::none : step.failure;
    if (step.ok) t.next = step.apex;
  } catch (const InputError&) {
    t.refused = true;
  }
  if (!t.ok()) t.next = {NAN, NAN, NAN};
  return t;
}

double outcome(const Transition& t) {
  return t.refused ? kRefused : static_cast<double>(t.failure);
}

// The values of a cell's rows, in the order of value_columns().
constexpr std::size_t kRowValues = 6;  // alpha, k | dE, d, y_next, vx_next, outcome

class ViabilityWorker final : public CellWorker {
 public:
  explicit ViabilityWorker(std::shared_ptr<const Shared> shared) : shared_(std::move(shared)) {}

  // Every transition of one state.
  CellRows compute(std::size_t state) override {
    const ViabilityProblem& p = shared_->problem;
    const StepModel& model = *p.model;
    if (!data_) data_ = model.make_data();
    const Apex start = p.states.apex(state, p.x, model.mass(), model.gravity());
    CellRows rows;
    rows.values.reserve(p.actions.size() * p.disturbances.size() * kRowValues);
    for (std::size_t a = 0; a < p.actions.size(); ++a) {
      const StepCommand command = p.actions.command(a);
      const double second = p.actions.kind == ActionKind::alpha_k ? *command.k : command.dE;
      for (std::size_t d = 0; d < p.disturbances.size(); ++d) {
        const Transition t = transition(model, *data_, start, command, *shared_->grounds[d]);
        rows.values.insert(rows.values.end(), {command.alpha, second, p.disturbances[d], t.next.y,
                                               t.next.vx, outcome(t)});
      }
    }
    return rows;
  }

 private:
  std::shared_ptr<const Shared> shared_;
  std::unique_ptr<StepData> data_;  // the worker's workspace of the problem's model
};

nlohmann::json grid_identity(const ViabilityProblem& p) {
  return {{"states",
           {{"kind", static_cast<int>(p.states.kind)},
            {"first", p.states.first},
            {"speed", p.states.speed},
            {"E", p.states.E}}},
          {"actions",
           {{"kind", static_cast<int>(p.actions.kind)},
            {"alpha", p.actions.alpha},
            {"second", p.actions.second}}},
          {"disturbances", p.disturbances},
          {"x", p.x}};
}

// InputError unless the model takes an energy change (plain SLIP refuses any dE).
void check_takes_energy_change(const StepModel& model) {
  const std::unique_ptr<StepData> probe = model.make_data();
  StepCommand command;
  command.dE = 1e-6;
  const double l0 = model.touchdown_length();
  try {
    model.step(*probe, {0.0, 1.5 * l0, 1.0}, command, FlatTerrain(0.0));
  } catch (const InputError&) {
    throw InputError("action.dE",
                     "used with a model that takes an energy change (SLIPic, the ODE leg)",
                     "a " + model.name() + " model");
  }
}

bool all_refused(const StateActionMap& map) {
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a)
      for (std::size_t d = 0; d < map.disturbance_count(); ++d)
        if (!map.at(s, a, d).refused) return false;
  return map.state_count() * map.action_count() > 0;
}

}  // namespace

void check_problem(const ViabilityProblem& problem) {
  if (!problem.model) throw InputError("model", "a hopping model", "none");
  const StepModel& model = *problem.model;
  check_apex({problem.x, 1.0, 0.0});  // x finite and within the models' +-1e6 m
  check_state_grid(problem.states, model.mass(), model.gravity());
  check_action_grid(problem.actions);
  check_disturbances(problem.disturbances);
  check_viability_size(double(problem.states.size()), double(problem.actions.size()),
                       double(problem.disturbances.size()));
  const auto& dE = problem.actions.second;
  if (problem.actions.kind != ActionKind::alpha_dE ||
      std::all_of(dE.begin(), dE.end(), [](double v) { return v == 0; }))
    return;
  if (problem.states.kind != StateKind::height_speed)
    throw InputError("action.dE",
                     "0 unless the states are (y, vx) (vx = hop.range(...) instead of E =): an "
                     "energy change leaves the energy level",
                     "{" + format_number(dE.front()) + ", ..., " + format_number(dE.back()) + "}");
  check_takes_energy_change(model);
}

Study viability_study(const ViabilityProblem& problem) {
  check_problem(problem);
  auto shared = share(problem);
  Study study;
  study.cells = problem.states.size();
  study.key_columns = {"state", problem.states.first_name()};
  study.key_units = {"", problem.states.kind == StateKind::normalized_height ? "" : "m"};
  if (problem.states.axes() == 2) {
    study.key_columns.push_back("vx");
    study.key_units.push_back("m/s");
  }
  study.key = [shared](std::size_t cell) {
    const std::array<double, 2> c = shared->problem.states.coordinates(cell);
    std::vector<double> key = {double(cell + 1), c[0]};
    if (shared->problem.states.axes() == 2) key.push_back(c[1]);
    return key;
  };
  const ActionGrid& actions = problem.actions;
  study.value_columns = {"alpha",   actions.kind == ActionKind::alpha_k ? "k" : "dE",
                         "d",       "y_next",
                         "vx_next", "outcome"};
  study.value_units = {"rad", actions.kind == ActionKind::alpha_k ? "N/m" : "J", "m", "m", "m/s",
                       ""};
  study.make_worker = [shared] { return std::make_unique<ViabilityWorker>(shared); };
  study.thread_safe =
      problem.model->thread_safe() && std::all_of(shared->grounds.begin(), shared->grounds.end(),
                                                  [](const auto& g) { return g->thread_safe(); });
  study.identity = {{"study", "viability"},
                    {"model", model_identity(*problem.model)},
                    {"terrain", terrain_identity(*raised_terrain(problem.terrain, 0.0))},
                    {"grids", grid_identity(problem)}};
  return study;
}

StateActionMap state_action_map(const ViabilityProblem& problem, const StudyResult& result) {
  StateActionMap map(problem.states, problem.actions, problem.disturbances, problem.model->mass(),
                     problem.model->gravity());
  const std::size_t per_state = map.action_count() * map.disturbance_count();
  for (std::size_t s = 0; s < map.state_count(); ++s) {
    const CellResult& cell = result.cells.at(s);
    const bool done =
        cell.status == CellStatus::done && cell.rows.values.size() == per_state * kRowValues;
    for (std::size_t i = 0; i < per_state; ++i) {
      Transition& t = map.at(s, i / map.disturbance_count(), i % map.disturbance_count());
      if (!done) {
        t.cell_error = true;
        continue;
      }
      const double* row = &cell.rows.values[i * kRowValues];
      const int code = static_cast<int>(row[5]);
      t.refused = code == kRefused;
      t.failure = code > 0 ? static_cast<Failure>(code) : Failure::none;
      if (t.ok()) t.next = {NAN, row[3], row[4]};
    }
  }
  if (all_refused(map))
    throw InputError("the model refused every step: " + refusal_reason(problem, map));
  return map;
}

StateActionMap compute_state_action_map(const ViabilityProblem& problem,
                                        const EngineOptions& options) {
  const Study study = viability_study(problem);
  const StudyResult result = run_study(study, options);
  if (result.end == StudyEnd::interrupted)
    throw Interrupted("interrupted after " + std::to_string(result.cells_done) + " of " +
                      std::to_string(result.cells.size()) + " states");
  if (result.end == StudyEnd::failed)
    throw std::runtime_error((result.failed_cell == StudyResult::kNoCell
                                  ? ""
                                  : describe_cell(study, result.failed_cell) + " failed: ") +
                             result.message);
  return state_action_map(problem, result);
}

std::string refusal_reason(const ViabilityProblem& problem, const StateActionMap& map) {
  const auto shared = share(problem);
  const StepModel& model = *problem.model;
  const std::unique_ptr<StepData> data = model.make_data();
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a)
      for (std::size_t d = 0; d < map.disturbance_count(); ++d) {
        if (!map.at(s, a, d).refused) continue;
        try {
          model.step(*data, map.states().apex(s, problem.x, model.mass(), model.gravity()),
                     map.actions().command(a), *shared->grounds[d]);
        } catch (const InputError& e) {
          return e.what();
        }
      }
  return "";
}

}  // namespace hoplab
