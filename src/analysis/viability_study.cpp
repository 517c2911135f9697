#include "hoplab/analysis/viability_study.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/raised_terrain.hpp"

namespace hoplab {
namespace {

// The ground of each disturbance, in the map's order.
std::vector<std::shared_ptr<const Terrain>> grounds(const ViabilityProblem& problem,
                                                    const StateActionMap& map) {
  std::vector<std::shared_ptr<const Terrain>> out;
  for (double d : map.disturbances()) out.push_back(raised_terrain(problem.terrain, d));
  return out;
}

// One step; a command the model refuses from this apex is `refused`.
Transition transition(StepModel& model, const Apex& start, const StepCommand& command,
                      const Terrain& ground) {
  Transition t;
  try {
    StepResult step = model.step(start, command, ground);
    t.failure = step.ok ? Failure::none : step.failure;
    if (step.ok) t.next = step.apex;
  } catch (const InputError&) {
    t.refused = true;
  }
  if (!t.ok()) t.next = {NAN, NAN, NAN};
  return t;
}

// Every transition of one state (a cell of the study).
void step_state(StepModel& model, const ViabilityProblem& problem,
                const std::vector<std::shared_ptr<const Terrain>>& ground, std::size_t state,
                StateActionMap& map) {
  const Apex start = map.states().apex(state, problem.x, model.mass(), model.gravity());
  for (std::size_t a = 0; a < map.action_count(); ++a) {
    const StepCommand command = map.actions().command(a);
    for (std::size_t d = 0; d < ground.size(); ++d)
      map.at(state, a, d) = transition(model, start, command, *ground[d]);
  }
}

// The states on `threads` threads, each with its own model copy (simple loop; one state a cell).
void step_states(const ViabilityProblem& problem, const MapOptions& options, StateActionMap& map) {
  const auto ground = grounds(problem, map);
  const std::size_t cells = map.state_count();
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](bool report) {
    try {
      std::unique_ptr<StepModel> own = problem.model->clone();
      for (std::size_t cell = next++; cell < cells && !stop; cell = next++) {
        poll_interrupt();
        step_state(*own, problem, ground, cell, map);
        ++done;
        if (report && options.progress) options.progress(done, cells);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  unsigned threads = options.threads > 0 ? unsigned(options.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  bool safe =
      problem.model->thread_safe() &&
      std::all_of(ground.begin(), ground.end(), [](const auto& g) { return g->thread_safe(); });
  if (!safe) threads = 1;
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(cells, 1)));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work, false);
  work(true);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (options.progress) options.progress(done, cells);
}

// InputError unless the model takes an energy change (plain SLIP refuses any dE).
void check_takes_energy_change(const StepModel& model) {
  std::unique_ptr<StepModel> probe = model.clone();
  StepCommand command;
  command.dE = 1e-6;
  const double l0 = model.touchdown_length();
  try {
    probe->step({0.0, 1.5 * l0, 1.0}, command, FlatTerrain(0.0));
  } catch (const InputError& e) {
    throw InputError("action.dE",
                     "used with a model that takes an energy change (SLIPic, the ODE leg)",
                     "a " + model.name() + " model (" + e.what() + ")");
  }
}

}  // namespace

void check_problem(const ViabilityProblem& problem) {
  if (!problem.model) throw InputError("model", "a hopping model", "none");
  const StepModel& model = *problem.model;
  require_finite("x", problem.x);
  check_state_grid(problem.states, model.mass(), model.gravity());
  check_action_grid(problem.actions);
  check_disturbances(problem.disturbances);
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

StateActionMap compute_state_action_map(const ViabilityProblem& problem,
                                        const MapOptions& options) {
  check_problem(problem);
  if (options.threads < 0) throw InputError("threads", ">= 0", std::to_string(options.threads));
  StateActionMap map(problem.states, problem.actions, problem.disturbances, problem.model->mass(),
                     problem.model->gravity());
  step_states(problem, options, map);
  bool all_refused = map.state_count() * map.action_count() > 0;
  for (std::size_t s = 0; s < map.state_count() && all_refused; ++s)
    for (std::size_t a = 0; a < map.action_count() && all_refused; ++a)
      for (std::size_t d = 0; d < map.disturbance_count() && all_refused; ++d)
        all_refused = map.at(s, a, d).refused;
  if (all_refused)
    throw InputError("the model refused every step: " + refusal_reason(problem, map));
  return map;
}

std::string refusal_reason(const ViabilityProblem& problem, const StateActionMap& map) {
  const auto ground = grounds(problem, map);
  std::unique_ptr<StepModel> model = problem.model->clone();
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a)
      for (std::size_t d = 0; d < map.disturbance_count(); ++d) {
        if (!map.at(s, a, d).refused) continue;
        try {
          model->step(map.states().apex(s, problem.x, model->mass(), model->gravity()),
                      map.actions().command(a), *ground[d]);
        } catch (const InputError& e) {
          return e.what();
        }
      }
  return "";
}

}  // namespace hoplab
