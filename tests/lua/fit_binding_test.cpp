// hop.fit_leg, hop.leg_readouts, hop.leg_targets, hop.target_residual, hop.largest_stable_speed
// and hop.leg{preset=} from Lua: results consistent with their own definitions (residuals in
// tolerances, the CSV holds the rows returned), the default leg kept, and errors naming the
// parameter.
#include <cstdio>
#include <filesystem>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using FitBindingTest = LuaTest;

TEST_F(FitBindingTest, TheDefaultLegIsStillTheFig2Leg) {
  Results r = results(R"(
    local a, b, c = hop.leg{}:params(), hop.leg{preset = "fig2"}:params(),
                    hop.leg{preset = "default"}:params()
    return {a = a.body_mass + 10 * a.thigh.mass + 100 * a.shank.length, ka = a.knee,
            b = b.body_mass + 10 * b.thigh.mass + 100 * b.shank.length, kb = b.knee,
            c = c.body_mass + 10 * c.thigh.mass + 100 * c.shank.length})");
  EXPECT_EQ(r.num("a"), 3.6 + 12 + 20);  // the README's default leg
  EXPECT_EQ(r.num("b"), r.num("a"));
  EXPECT_EQ(r.num("c"), r.num("a"));
  EXPECT_EQ(r.str("ka"), "forward");
  EXPECT_EQ(r.str("kb"), "forward");
}

TEST_F(FitBindingTest, OptionsChangeThePresetTheyAreGivenWith) {
  Results r = results(R"(
    local p = hop.leg{preset = "paper"}:params()
    local q = hop.leg{preset = "paper", shank = {mass = 0.3}, knee = "forward"}:params()
    return {total = q.total_mass, expected = p.total_mass - p.shank.mass + 0.3,
            length = q.shank.length - p.shank.length, thigh = q.thigh.mass - p.thigh.mass,
            knee = q.knee, total_mass = p.total_mass})");
  EXPECT_NEAR(r.num("total"), r.num("expected"), 1e-12);
  EXPECT_EQ(r.num("length"), 0);
  EXPECT_EQ(r.num("thigh"), 0);
  EXPECT_EQ(r.str("knee"), "forward");
  EXPECT_NEAR(r.num("total_mass"), 5.4, 1e-12);  // the paper's robot
}

TEST_F(FitBindingTest, ReadoutResidualsAreInTolerancesOfTheTarget) {
  Results r = results(R"(
    local t = hop.leg_readouts{targets = {"fig2_alpha", "touchdown_loss"}}
    local a = t.fig2_alpha
    local res, met = hop.target_residual("fig2_alpha", a.value)
    return {residual = a.residual, by_hand = (a.value - a.paper) / a.tolerance, again = res,
            met = tostring(a.met), met_again = tostring(met), within = tostring(math.abs(res) <= 1),
            paper = a.paper, loss = t.touchdown_loss.value, n = #hop.leg_targets()})");
  EXPECT_DOUBLE_EQ(r.num("residual"), r.num("by_hand"));
  EXPECT_DOUBLE_EQ(r.num("again"), r.num("residual"));
  EXPECT_EQ(r.str("met"), r.str("within"));
  EXPECT_EQ(r.str("met_again"), r.str("within"));
  EXPECT_NEAR(r.num("paper"), 17.8 * M_PI / 180, 1e-15);
  EXPECT_GT(r.num("loss"), 0);
  EXPECT_EQ(r.num("n"), 19);
}

TEST_F(FitBindingTest, TheFitWritesTheRowsItReturns) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hoplab_fit_binding_test.csv").string();
  Results r = results(R"(
    local f = hop.fit_leg{targets = {"fig2_alpha", {name = "fig2_l0_plus", tolerance = 0.001}},
                          free = {"shank.mass"}, max_evaluations = 8, quiet = true,
                          out = ")" +
                      path + R"("}
    local row = f.rows[2]
    local lines = {}
    for line in io.lines(f.path) do lines[#lines + 1] = line end
    local leg = f.leg:params()
    return {rows = #f.rows, tolerance = row.tolerance,
            residual = row.residual, by_hand = (row.fitted - row.paper) / row.tolerance,
            lines = #lines, header = lines[1], evaluations = f.evaluations,
            free = f.free[1].name, fitted = f.free[1].fitted, shank = leg.shank.mass,
            total = leg.total_mass, cost = f.cost,
            cost_by_hand = f.rows[1].residual ^ 2 + f.rows[2].residual ^ 2})");
  EXPECT_EQ(r.num("rows"), 2);
  EXPECT_EQ(r.num("tolerance"), 0.001);
  EXPECT_DOUBLE_EQ(r.num("residual"), r.num("by_hand"));
  EXPECT_EQ(r.num("lines"), 3);
  EXPECT_EQ(r.str("header"),
            "target,figure,quantity,unit,sense,paper,tolerance,start,fitted,residual,met,note");
  EXPECT_LE(r.num("evaluations"), 8);
  EXPECT_EQ(r.str("free"), "shank.mass");
  EXPECT_EQ(r.num("fitted"), r.num("shank"));
  EXPECT_NEAR(r.num("total"), 5.4, 1e-12);
  EXPECT_NEAR(r.num("cost"), r.num("cost_by_hand"), 1e-9 * r.num("cost"));
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".json");
}

TEST_F(FitBindingTest, LargestStableSpeedIsAStableFixedPointAtItsEnergy) {
  Results r = results(R"(
    local m = hop.slipic{leg = hop.leg{preset = "paper", knee = "backward"}}
    local tr = hop.largest_stable_speed{model = m, E = 35, alpha_min = hop.deg(-30),
                                        alpha_max = hop.deg(35), n_alpha = 14,
                                        y = hop.range(0.2, 1.0, 60)}
    local vx, y, alpha = tr:column("vx")[1], tr:column("y")[1], tr:column("alpha")[1]
    local next = m:apex_map{y = y, alpha = alpha, E = 35}
    local mass = m:params().m
    return {E = 0.5 * mass * vx * vx + mass * 9.81 * y, y = y, next = next.y,
            edge = tr:column("at_edge")[1], slope = tr:column("slope")[1]})");
  EXPECT_NEAR(r.num("E"), 35, 1e-9);
  EXPECT_NEAR(r.num("next"), r.num("y"), 1e-8);
  EXPECT_EQ(r.num("edge"), 0);
  EXPECT_LT(std::abs(r.num("slope")), 1);
}

TEST_F(FitBindingTest, BadInput) {
  // A step the ODE leg refuses made every Fig. 5 target NaN (issue 27).
  EXPECT_EQ(error_of("hop.fit_leg{dt = 1e-7}"),
            "test:1: hop.fit_leg: dt must be in [1e-6, 0.001], got 1e-7");
  EXPECT_EQ(error_of("hop.leg{preset = 'nope'}"),
            "test:1: hop.leg: preset must be one of \"paper\", \"fig2\", \"default\", got "
            "\"nope\"");
  EXPECT_EQ(
      error_of("hop.fit_leg{targets = {'fig9'}}")
          .rfind("test:1: hop.fit_leg: targets must be names of hoplab's targets (fig2_alpha, ", 0),
      0u);
  EXPECT_EQ(error_of("hop.fit_leg{targets = {}}"),
            "test:1: hop.fit_leg: targets must be a non-empty list, got an empty one");
  EXPECT_EQ(error_of("hop.fit_leg{targets = {{name = 'fig2_alpha', tolerance = -1}}}"),
            "test:1: hop.fit_leg: targets[1].tolerance must be > 0, got -1");
  EXPECT_EQ(
      error_of("hop.fit_leg{free = {'x'}}")
          .rfind("test:1: hop.fit_leg: free must be names of leg coordinates (thigh.mass, ", 0),
      0u);
  EXPECT_EQ(
      error_of("hop.fit_leg{bounds = {['thigh.mass'] = {1}}}"),
      "test:1: hop.fit_leg: bounds.thigh.mass must be a list {lower, upper}, got a list of 1");
  EXPECT_EQ(error_of("hop.fit_leg{out = ''}"),
            "test:1: hop.fit_leg: out must be a file name, got \"\"");
  EXPECT_EQ(error_of("hop.fit_leg{start = hop.slip{}}"),
            "test:1: hop.fit_leg: start must be a hop.Leg, got hop.Slip");
  EXPECT_EQ(error_of("hop.fit_leg{max_evaluations = 0}")
                .rfind("test:1: hop.fit_leg: max_evaluations must be", 0),
            0u);
  EXPECT_EQ(error_of("hop.leg_readouts{leg = 3}"),
            "test:1: hop.leg_readouts: leg must be a hop.Leg, got 3");
  EXPECT_EQ(error_of("hop.target_residual('fig2_alpha', 'x')"),
            "test:1: hop.target_residual: value must be a number, got \"x\"");
  EXPECT_EQ(error_of("hop.largest_stable_speed{model = hop.slip{}, E = {}, alpha_min = 0, "
                     "alpha_max = 0.3}"),
            "test:1: hop.largest_stable_speed: E must be a non-empty list, got an empty one");
  EXPECT_EQ(error_of("hop.largest_stable_speed{model = hop.slip{}, E = 30, alpha_min = 0, "
                     "alpha_max = 0.3, y = {0.3, 0.4, 0.6}}"),
            "test:1: hop.largest_stable_speed: y must be at least 2 evenly spaced ascending "
            "heights (hop.range(y_min, y_max, n)), got 3 values");
  EXPECT_EQ(error_of("hop.largest_stable_speed{model = hop.slip{}, E = 30, alpha_min = 0.3, "
                     "alpha_max = 0.1}"),
            "test:1: hop.largest_stable_speed: alpha_max must be > alpha_min = 0.3, got 0.1");
}

}  // namespace
}  // namespace hoplab::lua
