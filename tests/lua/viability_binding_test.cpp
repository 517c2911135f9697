// hop.viability from Lua: the kernel recomputed here from the pairs trace, next apexes against
// m:step, worker-count independence, robustness and capture sets against their traces, every
// model (SLIPic with dE, the ODE leg on flat ground and on steps), checkpoints, and each bad
// input rule as an error naming the function, the option, the rule and the value.
#include <unistd.h>

#include <filesystem>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using ViabilityBindingTest = LuaTest;

// The robot-scale SLIP at 35 J, s states and 12 alphas.
const char* kSlipCall = R"(
  local m = hop.slip{}
  local v = hop.viability{model = m, state = {s = hop.range(0.55, 0.95, 17)}, E = 35,
                          action = {alpha = hop.range(hop.deg(14), hop.deg(36), 12)}}
)";

TEST_F(ViabilityBindingTest, KernelEqualsTheIterationOverThePairsTrace) {
  Results r = results(std::string(kSlipCall) + R"(
    local state, nxt = v.pairs:column("state"), v.pairs:column("next_state")
    local inside = {}
    for i = 1, #v.states do inside[i] = true end
    local changed = true
    while changed do
      changed = false
      for s = 1, #v.states do
        local any = false
        for p = 1, #v.pairs do
          if state[p] == s and nxt[p] == nxt[p] and inside[nxt[p]] then any = true end
        end
        if inside[s] and not any then inside[s], changed = false, true end
      end
    end
    local differ, size = 0, 0
    local in_kernel = v.states:column("in_kernel")
    for s = 1, #v.states do
      if (in_kernel[s] == 1) ~= inside[s] then differ = differ + 1 end
      if inside[s] then size = size + 1 end
    end
    return {differ = differ, size = size, kernel_size = v.kernel_size, n = #v.states}
  )");
  EXPECT_EQ(r.num("differ"), 0);
  EXPECT_EQ(r.num("kernel_size"), r.num("size"));
  EXPECT_GT(r.num("size"), 2);
  EXPECT_LT(r.num("size"), r.num("n"));
}

TEST_F(ViabilityBindingTest, KernelBoundsAndViablePairsAgreeWithTheTraces) {
  Results r = results(std::string(kSlipCall) + R"(
    local s, k = v.states:column("s"), v.states:column("in_kernel")
    local lo, hi = math.huge, -math.huge
    for i = 1, #v.states do
      if k[i] == 1 then lo, hi = math.min(lo, s[i]), math.max(hi, s[i]) end
    end
    local viable = 0
    for _, x in ipairs(v.pairs:column("viable")) do viable = viable + x end
    return {lo = lo, hi = hi, kernel_lower = v.kernel_lower, kernel_upper = v.kernel_upper,
            viable = viable, viable_pairs = v.viable_pairs, rows = #v.pairs}
  )");
  EXPECT_EQ(r.num("kernel_lower"), r.num("lo"));
  EXPECT_EQ(r.num("kernel_upper"), r.num("hi"));
  EXPECT_EQ(r.num("viable_pairs"), r.num("viable"));
  EXPECT_EQ(r.num("rows"), 17 * 12);
}

TEST_F(ViabilityBindingTest, NextApexesAreTheModelsSteps) {
  Results r = results(std::string(kSlipCall) + R"(
    local worst, compared = 0, 0
    local y, vx, alpha = v.pairs:column("y"), v.pairs:column("vx"), v.pairs:column("alpha")
    local yn, fail = v.pairs:column("y_next"), v.pairs:column("failure")
    for p = 1, #v.pairs, 7 do
      local step = m:step{y = y[p], vx = vx[p], alpha = alpha[p]}
      if step.ok then
        worst = math.max(worst, math.abs(step.y - yn[p]))
        compared = compared + 1
      else
        assert(v.failures[fail[p]] == step.failure, step.failure)
      end
    end
    return {worst = worst, compared = compared}
  )");
  EXPECT_EQ(r.num("worst"), 0.0);
  EXPECT_GT(r.num("compared"), 5);
}

TEST_F(ViabilityBindingTest, SameResultForOneAndTwoWorkers) {
  Results r = results(R"(
    local function run(workers)
      return hop.viability{model = hop.slipic{}, state = {y = hop.range(0.35, 0.6, 9)}, E = 35,
                           action = {alpha = hop.range(hop.deg(8), hop.deg(24), 9)},
                           terrain_disturbance = {-0.02, 0, 0.02}, workers = workers}
    end
    local a, b = run(1), run(2)
    local differ = 0
    for _, name in ipairs(a.pairs:columns()) do
      local x, y = a.pairs:column(name), b.pairs:column(name)
      for i = 1, #x do
        if x[i] ~= y[i] and (x[i] == x[i] or y[i] == y[i]) then differ = differ + 1 end
      end
    end
    return {differ = differ, a = a.kernel_size, b = b.kernel_size}
  )");
  EXPECT_EQ(r.num("differ"), 0);
  EXPECT_EQ(r.num("a"), r.num("b"));
  EXPECT_GT(r.num("a"), 0);
}

TEST_F(ViabilityBindingTest, RobustSetsCountTheStatesTraceMargins) {
  Results r = results(R"(
    local v = hop.viability{model = hop.slipic{}, state = {y = hop.range(0.35, 0.62, 10)},
                            E = 35, action = {alpha = hop.range(hop.deg(6), hop.deg(26), 11)},
                            terrain_disturbance = hop.range(-0.04, 0.04, 5)}
    local margin = v.states:column("robust_margin")
    local mismatches = 0
    for _, set in ipairs(v.robust) do
      local count = 0
      for i = 1, #margin do if margin[i] >= set.range - 1e-12 then count = count + 1 end end
      if count ~= set.states then mismatches = mismatches + 1 end
      assert(set.kernel <= v.kernel_size)
    end
    return {sets = #v.robust, mismatches = mismatches, first = v.robust[1].range,
            last = v.robust[2].range}
  )");
  EXPECT_EQ(r.num("sets"), 2);
  EXPECT_EQ(r.num("mismatches"), 0);
  EXPECT_NEAR(r.num("first"), 0.02, 1e-15);
  EXPECT_NEAR(r.num("last"), 0.04, 1e-15);
}

TEST_F(ViabilityBindingTest, OneStepCaptureStatesHaveAnActionOntoTheTarget) {
  Results r = results(std::string(kSlipCall) + R"(
    local w = hop.viability{model = m, state = {s = hop.range(0.55, 0.95, 17)}, E = 35,
                            action = {alpha = hop.range(hop.deg(14), hop.deg(36), 12)},
                            target = {s = 0.8}, capture_steps = 3}
    local steps, target = w.states:column("capture_steps"), w.states:column("target")
    local goal
    for i = 1, #target do if target[i] == 1 then goal = i end end
    local state, nxt = w.pairs:column("state"), w.pairs:column("next_state")
    local one, without = 0, 0
    for s = 1, #steps do
      if steps[s] == 1 then
        one = one + 1
        local found = false
        for p = 1, #w.pairs do
          if state[p] == s and nxt[p] == goal then found = true end
        end
        if not found then without = without + 1 end
      end
    end
    return {one = one, without = without, goal = goal, c1 = w.capture[1] - 1}
  )");
  EXPECT_EQ(r.num("goal"), 11);  // s = 0.8 is the 11th of 0.55, 0.575, ...
  EXPECT_GT(r.num("one"), 0);
  EXPECT_EQ(r.num("without"), 0);
  EXPECT_EQ(r.num("c1"), r.num("one"));  // C_1 is the target and the one-step states
}

TEST_F(ViabilityBindingTest, AnApexBelowTheTouchdownHeightIsAFailedCell) {
  Results r = results(R"(
    local v = hop.viability{model = hop.slip{}, state = {y = {0.1, 0.5}}, E = 35,
                            action = {alpha = {0.3, 0.4}}}
    return {name = v.failures[v.pairs:column("failure")[1]], kernel = v.kernel_size}
  )");
  EXPECT_EQ(r.str("name"), "apex_below_touchdown");
}

TEST_F(ViabilityBindingTest, SlipicTakesEnergyChangesOnStatesWithSpeed) {
  Results r = results(R"(
    local v = hop.viability{model = hop.slipic{}, state = {y = hop.range(0.4, 0.55, 4)},
                            vx = hop.range(2.0, 3.0, 3),
                            action = {alpha = hop.range(hop.deg(12), hop.deg(22), 3),
                                      dE = {-1, 0, 1}}}
    local E, dE = v.pairs:column("E"), v.pairs:column("dE")
    local yn, vn = v.pairs:column("y_next"), v.pairs:column("vx_next")
    local worst = 0
    for p = 1, #v.pairs do
      if yn[p] == yn[p] then
        local next_E = 5.4 * 9.81 * yn[p] + 0.5 * 5.4 * vn[p] ^ 2
        worst = math.max(worst, math.abs(next_E - E[p] - dE[p]))
      end
    end
    return {rows = #v.pairs, states = #v.states, worst = worst}
  )");
  EXPECT_EQ(r.num("rows"), 12 * 9);
  EXPECT_EQ(r.num("states"), 12);
  EXPECT_LT(r.num("worst"), 1e-8);  // SLIPic's energy changes by exactly dE
}

TEST_F(ViabilityBindingTest, TheOdeLegRunsOnFlatGroundAndOnSteps) {
  Results r = results(R"(
    local sim = hop.legsim{}
    local function run(terrain, d)
      return hop.viability{model = sim:model(), state = {y = {0.48, 0.5}}, E = 43.4,
                           action = {alpha = {hop.deg(17), hop.deg(19)}}, terrain = terrain,
                           terrain_disturbance = d}
    end
    local flat = run(0)
    local steps = run(hop.terrain.steps{{x = 0, h = 0}, {x = 0.4, h = 0.03}}, {0, 0.01})
    local vx = flat.pairs:column("vx")[3]
    local step = sim:model():step{y = 0.5, vx = vx, alpha = hop.deg(17)}
    return {flat_rows = #flat.pairs, steps_rows = #steps.pairs,
            flat_y = flat.pairs:column("y_next")[3], step_y = step.y,
            higher = steps.pairs:column("y_next")[3] - flat.pairs:column("y_next")[3],
            robust_columns = #steps.pairs:columns() - #flat.pairs:columns()}
  )");
  EXPECT_EQ(r.num("flat_rows"), 4);
  EXPECT_EQ(r.num("steps_rows"), 4);
  EXPECT_EQ(r.num("flat_y"), r.num("step_y"));
  EXPECT_NE(r.num("higher"), 0.0);        // the step under the stance changes the next apex
  EXPECT_EQ(r.num("robust_columns"), 3);  // robust_lower, robust_upper, robust_margin
}

TEST_F(ViabilityBindingTest, ACheckpointIsResumed) {
  char pattern[] = "/tmp/hoplab-viability-lua-XXXXXX";
  const std::filesystem::path dir = mkdtemp(pattern);
  const std::string call =
      "hop.viability{model = hop.slip{}, state = {s = hop.range(0.6, 0.9, "
      "7)}, E = 35, action = {alpha = hop.range(0.3, 0.5, 5)}, checkpoint = '" +
      (dir / "v.ckpt").string() + "'}";
  Results r = results("local a = " + call + " local b = " + call +
                      " return {a = a.viable_pairs, b = b.viable_pairs}");
  EXPECT_EQ(r.num("a"), r.num("b"));
  EXPECT_TRUE(std::filesystem::exists(dir / "v.ckpt"));
  std::filesystem::remove_all(dir);
}

TEST_F(ViabilityBindingTest, BadGridsAreErrors) {
  const std::string head = "hop.viability{model = hop.slip{}, ";
  EXPECT_EQ(error_of(head + "state = {s = {}}, E = 35, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: state.s must be a non-empty strictly ascending list of finite "
            "numbers, got an empty list");
  EXPECT_EQ(error_of(head + "state = {y = {0.5, 0.4}}, E = 35, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: state.y[2] must be > state.y[1] = 0.5 (a strictly ascending "
            "list), got 0.4");
  EXPECT_EQ(error_of(head + "state = {s = {0.5}}, E = 35, action = {alpha = {}}}"),
            "test:1: hop.viability: action.alpha must be a non-empty strictly ascending list of "
            "finite numbers, got an empty list");
  EXPECT_EQ(error_of(head + "state = {s = {0.5}}, E = 35, action = {alpha = {0.4, 0.3}}}"),
            "test:1: hop.viability: action.alpha[2] must be > action.alpha[1] = 0.4 (a strictly "
            "ascending list), got 0.3");
  EXPECT_EQ(error_of(head + "state = {s = {0.5}}, E = 35, action = {alpha = {0.3}}, "
                            "terrain_disturbance = {-0.01, 0.01}}"),
            "test:1: hop.viability: terrain_disturbance must be a list that contains 0, the "
            "nominal ground (an odd count for a symmetric hop.range), got {-0.01, 0.01} (2 "
            "values)");
}

TEST_F(ViabilityBindingTest, StatesOutsideThePhysicalRangeAreErrors) {
  const std::string head = "hop.viability{model = hop.slip{}, ";
  EXPECT_EQ(error_of(head + "state = {s = {0.5, 1.2}}, E = 35, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: state.s[2] must be in (0, 1] (s = m g y / E), got 1.2");
  EXPECT_EQ(error_of(head + "state = {y = {-0.1, 0.5}}, vx = {2}, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: state.y[1] must be > 0 (m, above the ground), got -0.1");
  EXPECT_EQ(error_of(head + "state = {y = {0.5}}, vx = {-1}, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: vx[1] must be >= 0 (m/s), got -1");
  EXPECT_EQ(error_of(head + "state = {y = {0.5}}, E = 0, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: E must be > 0, got 0");
}

TEST_F(ViabilityBindingTest, GridsTooLargeAreRefusedNamingTheSize) {
  const std::string message = error_of(
      "hop.viability{model = hop.slip{}, state = {s = hop.range(0.1, 0.9, 200000)}, "
      "E = 35, action = {alpha = hop.range(0.1, 0.5, 10000)}}");
  EXPECT_EQ(message.rfind("test:1: hop.viability: states x actions x terrain_disturbance must "
                          "be at most 4 GiB of map, got 200000 x 10000 x 1 = 2000000000 "
                          "transitions, ",
                          0),
            0u)
      << message;
}

TEST_F(ViabilityBindingTest, StateAndActionShapesAreChecked) {
  const std::string head = "hop.viability{model = hop.slip{}, ";
  EXPECT_EQ(error_of(head + "state = {s = {0.5}}, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: E must be given (or vx = hop.range(...) for states (y, vx)), "
            "got nil");
  EXPECT_EQ(error_of(head + "state = {s = {0.5}}, vx = {2}, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: state.s must be used with E = (s = m g y / E needs one "
            "energy level), got states (s, vx)");
  EXPECT_EQ(error_of(head + "state = {y = {0.5}, s = {0.5}}, E = 35, action = {alpha = {0.3}}}"),
            "test:1: hop.viability: state must be {y = list} or {s = list} (one of them), got "
            "both");
  EXPECT_EQ(error_of(head + "state = {s = {0.5}}, E = 35, action = {alpha = {0.3}, k = {1}, "
                            "dE = {1}}}"),
            "test:1: hop.viability: action must be {alpha =}, {alpha =, k =} or {alpha =, dE =}, "
            "got both k and dE");
  EXPECT_EQ(
      error_of(head + "state = {s = {0.5}}, E = 35, action = {alpha = {0.3}, kk = {1}}}"),
      "test:1: hop.viability: unknown option action.kk; did you mean 'k'? (known: alpha, k, dE)");
  EXPECT_EQ(
      error_of(head + "state = {s = {0.5}}, E = 35, action = {alpha = {0.3}}, target = {y = 1}}"),
      "test:1: hop.viability: target.s must be given for these states, got nil");
}

TEST_F(ViabilityBindingTest, EnergyChangesNeedStatesWithSpeedAndAModelThatTakesThem) {
  EXPECT_EQ(
      error_of("hop.viability{model = hop.slipic{}, state = {y = {0.5}}, E = 35, action = "
               "{alpha = {0.3}, dE = {1}}}")
          .rfind("test:1: hop.viability: action.dE must be 0 unless the states are (y, vx)", 0),
      0u);
  EXPECT_EQ(error_of("hop.viability{model = hop.slip{}, state = {y = {0.5}}, vx = {2.5}, action "
                     "= {alpha = {0.3}, dE = {1}}}"),
            "test:1: hop.viability: action.dE must be used with a model that takes an energy "
            "change (SLIPic, the ODE leg), got a slip model");
}

}  // namespace
}  // namespace hoplab::lua
