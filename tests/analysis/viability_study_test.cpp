// State-action maps of real models: the SLIP kernel against one computed here from an
// independent integrator (Bulirsch-Stoer, tests/support) with its own grid rounding and
// fixed-point iteration; thread-count independence; the disturbed ground against a shifted
// start; failures as cells; refused commands; bad input.
#include "hoplab/analysis/viability_study.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>

#include "hoplab/analysis/viability.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "support/reference_slip.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

// Robot-scale SLIP (5.4 kg, 4000 N/m, 0.3 m) at 35 J: apex heights 0.28-0.64 m, alpha 15-35 deg.
ViabilityProblem slip_problem(const StepModel& model, int n_y = 13, int n_alpha = 11) {
  ViabilityProblem p;
  p.model = &model;
  p.states.kind = StateKind::height;
  p.states.first = linspace(0.28, 0.64, n_y);
  p.states.E = 35;
  p.actions.alpha = linspace(15 * deg, 35 * deg, n_alpha);
  return p;
}

// SLIP that raises (not an InputError: a defect) for a step from one apex height.
class RaisingSlip final : public StepModel {
 public:
  explicit RaisingSlip(double bad_y) : bad_y_(bad_y) {}
  std::unique_ptr<StepData> make_data() const override { return slip_.make_data(); }
  StepResult step(StepData& data, const Apex& start, const StepCommand& command,
                  const Terrain& terrain, StepRecorder* recorder) const override {
    if (start.y == bad_y_) throw std::runtime_error("boom");
    return slip_.step(data, start, command, terrain, recorder);
  }
  double mass() const override { return slip_.mass(); }
  double gravity() const override { return slip_.gravity(); }
  double stiffness() const override { return slip_.stiffness(); }
  double touchdown_length() const override { return slip_.touchdown_length(); }
  std::string name() const override { return "raising slip"; }
  std::vector<std::string> trajectory_columns() const override { return {}; }
  nlohmann::json parameters() const override { return slip_.parameters(); }

 private:
  double bad_y_;
  HybridModel slip_ = slip_model();
};

std::string error_of(const ViabilityProblem& p) {
  try {
    compute_state_action_map(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(ViabilityStudy, SlipKernelEqualsAnIndependentComputation) {
  HybridModel model = slip_model();
  const ViabilityProblem p = slip_problem(model);
  const StateActionMap map = compute_state_action_map(p);
  const ViabilityResult r = analyze_viability(map, {});

  // The same map from the reference integrator; the next apex rounded to the nearest height.
  const auto leg = reference::linear_leg(5.4, 4000, 0.3);
  const std::vector<double>& ys = p.states.first;
  const double h = ys[1] - ys[0];
  const int n = int(ys.size()), m = int(p.actions.alpha.size());
  std::vector<std::vector<int>> next(n, std::vector<int>(m, -1));
  for (int s = 0; s < n; ++s)
    for (int a = 0; a < m; ++a) {
      const double vx = std::sqrt(2 * (35 - 5.4 * 9.81 * ys[s]) / 5.4);
      const reference::Step step = reference::step(leg, ys[s], vx, p.actions.alpha[a]);
      if (!step.ok || step.vx < 0) continue;
      const double cell = (step.y - ys[0]) / h;
      if (cell >= -0.5 && cell <= n - 0.5) next[s][a] = int(std::lround(cell));
    }
  std::vector<char> kernel(n, 1);
  for (bool changed = true; changed;) {
    changed = false;
    for (int s = 0; s < n; ++s) {
      bool any = false;
      for (int a = 0; a < m; ++a) any = any || (next[s][a] >= 0 && kernel[next[s][a]]);
      if (kernel[s] && !any) kernel[s] = 0, changed = true;
    }
  }
  EXPECT_EQ(r.kernel.inside, kernel);
  // The case is not trivial: some states are viable and some are not.
  EXPECT_GT(r.kernel.size, 2u);
  EXPECT_LT(r.kernel.size, std::size_t(n));
}

TEST(ViabilityStudy, SlipNextApexesEqualTheReferenceIntegrator) {
  HybridModel model = slip_model();
  const ViabilityProblem p = slip_problem(model, 5, 5);
  const StateActionMap map = compute_state_action_map(p);
  const auto leg = reference::linear_leg(5.4, 4000, 0.3);
  int compared = 0;
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a) {
      const Apex start = map.states().apex(s, 0.0, 5.4, 9.81);
      const reference::Step step = reference::step(leg, start.y, start.vx, p.actions.alpha[a]);
      const Transition& t = map.at(s, a, 0);
      EXPECT_EQ(t.ok(), step.ok && step.vx >= 0) << s << " " << a;
      if (!t.ok() || !step.ok) continue;
      EXPECT_NEAR(t.next.y, step.y, 1e-9);
      ++compared;
    }
  EXPECT_GT(compared, 5);
}

TEST(ViabilityStudy, KernelStatesKeepAViableActionOnSlip) {
  HybridModel model = slip_model();
  const ViabilityResult r = analyze_viability(compute_state_action_map(slip_problem(model)), {});
  for (std::size_t s = 0; s < r.kernel.inside.size(); ++s) {
    std::size_t viable = 0;
    for (std::size_t a = 0; a < r.landings.actions; ++a)
      viable += r.viable[s * r.landings.actions + a];
    EXPECT_EQ(viable > 0, bool(r.kernel.inside[s])) << "state " << s;
  }
}

TEST(ViabilityStudy, FewerActionsNeverGrowTheKernel) {
  HybridModel model = slip_model();
  ViabilityProblem p = slip_problem(model);
  const Kernel all = analyze_viability(compute_state_action_map(p), {}).kernel;
  p.actions.alpha = {p.actions.alpha[2], p.actions.alpha[5], p.actions.alpha[9]};
  const Kernel few = analyze_viability(compute_state_action_map(p), {}).kernel;
  for (std::size_t s = 0; s < all.inside.size(); ++s) EXPECT_LE(few.inside[s], all.inside[s]);
}

TEST(ViabilityStudy, SameMapForAnyThreadCount) {
  HybridModel model = slipic_model();
  ViabilityProblem p = slip_problem(model, 9, 7);
  p.disturbances = {-0.02, 0.0, 0.02};
  EngineOptions one, two;
  one.workers = 1;
  two.workers = 2;
  const StateActionMap a = compute_state_action_map(p, one);
  const StateActionMap b = compute_state_action_map(p, two);
  for (std::size_t s = 0; s < a.state_count(); ++s)
    for (std::size_t k = 0; k < a.action_count(); ++k)
      for (std::size_t d = 0; d < 3; ++d) {
        const Transition &x = a.at(s, k, d), &y = b.at(s, k, d);
        EXPECT_EQ(x.failure, y.failure);
        EXPECT_TRUE(x.next.y == y.next.y || (std::isnan(x.next.y) && std::isnan(y.next.y)));
        EXPECT_TRUE(x.next.vx == y.next.vx || (std::isnan(x.next.vx) && std::isnan(y.next.vx)));
      }
}

TEST(ViabilityStudy, ARaisingStateStopsTheStudyNamingIt) {
  const std::vector<double> ys = linspace(0.28, 0.64, 13);
  RaisingSlip model(ys[4]);
  try {
    compute_state_action_map(slip_problem(model));
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cell 5 (state = 5, y = 0.4", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("boom"), std::string::npos) << e.what();
  }
}

TEST(ViabilityStudy, ARecordedFailedStateIsNotViable) {
  const std::vector<double> ys = linspace(0.28, 0.64, 13);
  RaisingSlip model(ys[4]);
  EngineOptions record;
  record.on_error = OnError::record;
  const StateActionMap map = compute_state_action_map(slip_problem(model), record);
  EXPECT_TRUE(map.at(4, 0, 0).cell_error);
  EXPECT_FALSE(map.at(3, 0, 0).cell_error);
  const ViabilityResult r = analyze_viability(map, {});
  EXPECT_EQ(r.kernel.inside[4], 0);
  EXPECT_EQ(r.measure.measure[4], 0.0);
}

TEST(ViabilityStudy, ACheckpointedRerunGivesTheSameMap) {
  char pattern[] = "/tmp/hoplab-viability-XXXXXX";
  const std::filesystem::path dir = mkdtemp(pattern);
  HybridModel model = slip_model();
  const ViabilityProblem p = slip_problem(model, 7, 5);
  EngineOptions options;
  options.checkpoint = (dir / "map.ckpt").string();
  const StateActionMap first = compute_state_action_map(p, options);
  const Study study = viability_study(p);
  const StudyResult again = run_study(study, options);
  EXPECT_EQ(again.cells_resumed, 7u);
  const StateActionMap second = state_action_map(p, again);
  for (std::size_t s = 0; s < 7; ++s)
    for (std::size_t a = 0; a < 5; ++a) {
      EXPECT_EQ(first.at(s, a, 0).failure, second.at(s, a, 0).failure);
      EXPECT_TRUE(first.at(s, a, 0).next.y == second.at(s, a, 0).next.y ||
                  std::isnan(first.at(s, a, 0).next.y));
    }
  // Another grid is another study: its journal is refused.
  ViabilityProblem other = p;
  other.actions.alpha.back() += 0.01;
  EXPECT_THROW(compute_state_action_map(other, options), InputError);
  std::filesystem::remove_all(dir);
}

TEST(ViabilityStudy, RaisedGroundIsTheStepFromALowerApex) {
  // On flat ground raised by d, a step from (y, vx) is the step from (y - d, vx) raised by d.
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  ViabilityProblem p = slip_problem(model, 4, 3);
  p.disturbances = {-0.03, 0.0, 0.05};
  const StateActionMap map = compute_state_action_map(p);
  int compared = 0;
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a)
      for (std::size_t d = 0; d < 3; ++d) {
        const double offset = p.disturbances[d];
        Apex start = map.states().apex(s, 0.0, 5.4, 9.81);
        start.y -= offset;
        StepCommand command;
        command.alpha = p.actions.alpha[a];
        const StepResult step = model.step(*data, start, command, FlatTerrain(0));
        const Transition& t = map.at(s, a, d);
        ASSERT_EQ(t.ok(), step.ok);
        if (!step.ok) continue;
        EXPECT_NEAR(t.next.y, step.apex.y + offset, 1e-9);
        EXPECT_NEAR(t.next.vx, step.apex.vx, 1e-9);
        ++compared;
      }
  EXPECT_GT(compared, 10);
}

TEST(ViabilityStudy, DisturbedStepsAreTheStepsOnTheRaisedProfile) {
  // A riser 0.03 m high at x = 0.45 under the stance, raised by d: against the same steps
  // built with raised heights.
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  ViabilityProblem p = slip_problem(model, 4, 4);
  p.terrain =
      std::make_shared<PolylineTerrain>(std::vector<TerrainVertex>{{0.45, 0.0}, {0.45, 0.03}});
  p.disturbances = {-0.02, 0.0, 0.02};
  const StateActionMap map = compute_state_action_map(p);
  int compared = 0;
  for (std::size_t d = 0; d < 3; ++d) {
    const double h = p.disturbances[d];
    const PolylineTerrain raised({{0.45, 0.0 + h}, {0.45, 0.03 + h}});
    for (std::size_t s = 0; s < map.state_count(); ++s)
      for (std::size_t a = 0; a < map.action_count(); ++a) {
        StepCommand command;
        command.alpha = p.actions.alpha[a];
        const StepResult step =
            model.step(*data, map.states().apex(s, 0.0, 5.4, 9.81), command, raised);
        const Transition& t = map.at(s, a, d);
        ASSERT_EQ(t.failure, step.ok ? Failure::none : step.failure) << s << " " << a << " " << d;
        if (!step.ok) continue;
        EXPECT_NEAR(t.next.y, step.apex.y, 1e-9);
        ++compared;
      }
  }
  EXPECT_GT(compared, 10);
}

TEST(ViabilityStudy, AnApexBelowTheTouchdownHeightIsAFailedCell) {
  HybridModel model = slip_model();
  ViabilityProblem p = slip_problem(model, 3, 2);
  p.states.first = {0.2, 0.5, 0.6};  // 0.2 m is below l0 cos(alpha) for every alpha
  const StateActionMap map = compute_state_action_map(p);
  EXPECT_EQ(map.at(0, 0, 0).failure, Failure::apex_below_touchdown);
  EXPECT_EQ(map.at(0, 1, 0).failure, Failure::apex_below_touchdown);
  EXPECT_TRUE(std::isnan(map.at(0, 0, 0).next.y));
}

TEST(ViabilityStudy, NormalizedHeightStatesStartAtTheirEnergy) {
  HybridModel model = slip_model();
  ViabilityProblem p = slip_problem(model, 3, 2);
  p.states.kind = StateKind::normalized_height;
  p.states.first = {0.6, 0.75, 0.9};
  const StateActionMap map = compute_state_action_map(p);
  const Apex apex = map.states().apex(1, 0.0, 5.4, 9.81);
  EXPECT_NEAR(5.4 * 9.81 * apex.y / 35, 0.75, 1e-15);
  EXPECT_NEAR(5.4 * 9.81 * apex.y + 0.5 * 5.4 * apex.vx * apex.vx, 35, 1e-12);
  // The next state's s is its own energy's: SLIP keeps 35 J, so s' = m g y' / 35.
  int ok = 0;
  for (std::size_t s = 0; s < 3; ++s)
    for (std::size_t a = 0; a < 2; ++a) {
      const Transition& t = map.at(s, a, 0);
      if (!t.ok()) continue;
      EXPECT_NEAR(map.next_coordinates(t)[0], 5.4 * 9.81 * t.next.y / 35, 1e-9);
      ++ok;
    }
  EXPECT_GT(ok, 0);
}

TEST(ViabilityStudy, EnergyChangesBeyondTheLegAreRefusedCells) {
  // dE = -20 J is more than any impact loss here: SLIPic refuses it from every state, while
  // dE = 0 steps normally.
  HybridModel model = slipic_model();
  ViabilityProblem p;
  p.model = &model;
  p.states.kind = StateKind::height_speed;
  p.states.first = {0.45, 0.5};
  p.states.speed = {2.0, 2.5};
  p.actions.kind = ActionKind::alpha_dE;
  p.actions.alpha = {15 * deg, 18 * deg};
  p.actions.second = {-20, 0};
  const StateActionMap map = compute_state_action_map(p);
  EXPECT_TRUE(map.at(0, 0, 0).refused);  // alpha 15 deg, dE = -20
  EXPECT_FALSE(map.at(0, 1, 0).refused);
  EXPECT_NE(refusal_reason(p, map).find("dE"), std::string::npos) << refusal_reason(p, map);
}

TEST(ViabilityStudy, EveryCommandRefusedIsAnError) {
  HybridModel model = slipic_model();
  ViabilityProblem p;
  p.model = &model;
  p.states.kind = StateKind::height_speed;
  p.states.first = {0.5};
  p.states.speed = {2.5};
  p.actions.kind = ActionKind::alpha_dE;
  p.actions.alpha = {15 * deg};
  p.actions.second = {-20};
  EXPECT_EQ(error_of(p).rfind("the model refused every step: dE", 0), 0u) << error_of(p);
}

TEST(ViabilityStudy, BadGridsAreErrors) {
  HybridModel model = slip_model();
  ViabilityProblem p = slip_problem(model, 3, 3);
  p.states.first = {0.5, 0.4, 0.6};
  EXPECT_EQ(error_of(p),
            "state.y[2] must be > state.y[1] = 0.5 (a strictly ascending list), got 0.4");
  p = slip_problem(model, 3, 3);
  p.actions.alpha = {};
  EXPECT_EQ(error_of(p),
            "action.alpha must be a non-empty strictly ascending list of finite numbers, got an "
            "empty list");
  p = slip_problem(model, 3, 3);
  p.actions.alpha = {0.1, 2.0};
  EXPECT_EQ(error_of(p), "action.alpha[2] must be in (-pi/2, pi/2) rad, got 2");
  p = slip_problem(model, 3, 3);
  p.disturbances = {-0.02, 0.02};
  EXPECT_EQ(error_of(p),
            "terrain_disturbance must be a list that contains 0, the nominal ground (an odd count "
            "for a symmetric hop.range), got {-0.02, 0.02} (2 values)");
}

TEST(ViabilityStudy, StatesOutsideThePhysicalRangeAreErrors) {
  HybridModel model = slip_model();
  ViabilityProblem p = slip_problem(model, 3, 3);
  p.states.first = {0.3, 0.7};  // 35 J reach 0.6607 m
  EXPECT_EQ(error_of(p), "state.y[2] must be in (0, E / (m g)] = (0, " +
                             format_number(35 / (5.4 * 9.81)) +
                             "] m (the energy level's reach), got 0.7");
  p.states.kind = StateKind::normalized_height;
  p.states.first = {0.5, 1.01};
  EXPECT_EQ(error_of(p), "state.s[2] must be in (0, 1] (s = m g y / E), got 1.01");
  p.states.kind = StateKind::height_speed;
  p.states.first = {0.5};
  p.states.speed = {-1, 2};
  EXPECT_EQ(error_of(p), "vx[1] must be >= 0 (m/s), got -1");
}

TEST(ViabilityStudy, EnergyChangesNeedStatesWithSpeedAndAModelThatTakesThem) {
  HybridModel slipic = slipic_model();
  ViabilityProblem p = slip_problem(slipic, 3, 3);
  p.actions.kind = ActionKind::alpha_dE;
  p.actions.second = {0, 1};
  EXPECT_EQ(error_of(p).rfind("action.dE must be 0 unless the states are (y, vx)", 0), 0u)
      << error_of(p);
  HybridModel slip = slip_model();
  p.model = &slip;
  p.states.kind = StateKind::height_speed;
  p.states.first = {0.5};
  p.states.speed = {2.5};
  EXPECT_EQ(error_of(p),
            "action.dE must be used with a model that takes an energy change (SLIPic, the ODE "
            "leg), got a slip model");
}

TEST(ViabilityStudy, GridsTooLargeForMemoryAreRefusedBeforeAllocating) {
  HybridModel model = slip_model();
  ViabilityProblem p = slip_problem(model, 3, 3);
  p.states.first = linspace(0.3, 0.6, 100000);
  p.actions.alpha = linspace(0.1, 0.5, 10000);
  const std::string message = error_of(p);
  const std::string expected =
      "states x actions x terrain_disturbance must be at most 4 GiB of map, got 100000 x 10000 x "
      "1 = 1000000000 transitions, ";
  ASSERT_EQ(message.substr(0, expected.size()), expected);
  // At least the map itself: 1e9 transitions of at least 24 bytes (an apex) each.
  EXPECT_GT(std::stod(message.substr(expected.size())), 1e9 * 24 / (1024.0 * 1024 * 1024));
}

}  // namespace
}  // namespace hoplab
