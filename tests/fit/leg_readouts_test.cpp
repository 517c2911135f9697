// The paper's read-outs for a leg (fit/leg_readouts.hpp) against computations made here:
// ballistic flight, the massless-segment limit (SLIPic equals SLIP, and the knee torque is the
// leg force times the knee's distance from the hip-foot line), the leg's geometry, and the
// Fig. 4 energy step bracketed by dead-beat runs.
#include "hoplab/fit/leg_readouts.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/fit/leg_fit.hpp"
#include "hoplab/fit/leg_targets.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/presets.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;
constexpr double g = 9.81;

// The fig2 leg (0.2 m segments) with its segment masses scaled by `scale`, the total kept.
LegParams light(double scale, Knee knee) {
  LegParams leg = leg_preset("fig2");
  const double total = leg.total_mass();
  for (Segment* s : {&leg.thigh, &leg.shank}) {
    s->mass *= scale;
    s->inertia *= scale;
  }
  leg.body_mass = total - leg.thigh.mass - leg.shank.mass;
  leg.knee = knee;
  return leg;
}

double value(const std::vector<Readout>& r, std::size_t i) {
  EXPECT_TRUE(std::isfinite(r[i].value)) << r[i].note;
  return r[i].value;
}

TEST(LegReadouts, Fig2FlightIsTheBallisticArcToTheTouchdownHeight) {
  const LegParams leg = leg_preset("paper");
  auto r = leg_readouts(leg, {"fig2_alpha", "fig2_vy_before", "fig2_touchdown_x", "fig2_apex_x"});
  const double alpha = value(r, 0);
  const double drop = 0.5 - 0.30 * std::cos(alpha);  // apex 0.5 m to the touchdown height
  EXPECT_NEAR(value(r, 1), -std::sqrt(2 * g * drop), 1e-9);
  EXPECT_NEAR(value(r, 2), 2.5 * std::sqrt(2 * drop / g), 1e-9);
  EXPECT_GT(value(r, 3), value(r, 2));
}

TEST(LegReadouts, MasslessSegmentsGiveSlipsHopAndNoLoss) {
  HybridModel slip = slip_model();
  const std::unique_ptr<StepData> slip_data = slip.make_data();
  const double slip_alpha =
      periodic_alpha(slip, *slip_data, {0, 0.5, 2.5}, 1 * deg, 60 * deg, FlatTerrain(0))
          .front()
          .value;
  ReadoutSetup setup;
  setup.knee = Knee::forward;
  auto r = leg_readouts(
      light(1e-6, Knee::forward),
      {"fig2_alpha", "fig2_l0_plus", "touchdown_loss", "fig2_vy_before", "fig2_vy_after"}, setup);
  EXPECT_NEAR(value(r, 0), slip_alpha, 2e-4);
  EXPECT_NEAR(value(r, 1), 0.30, 1e-4);
  EXPECT_NEAR(value(r, 2), 0, 1e-5);
  EXPECT_NEAR(value(r, 3), value(r, 4), 1e-4);
}

TEST(LegReadouts, TheInnerKneeAngleIsTheTriangleOfTheCogFootDistance) {
  // foot - CoG = d1 e(a1) + d2 e(a2) with d1 = L1 - (m1 c1 + m2 L1) / m, d2 = L2 - m2 c2 / m,
  // so at |foot - CoG| = l0 the angle between the segments follows from the law of cosines.
  const LegParams leg = leg_preset("paper");
  const double m = leg.total_mass();
  const double d1 =
      leg.thigh.length - (leg.thigh.mass * leg.thigh.com + leg.shank.mass * leg.thigh.length) / m;
  const double d2 = leg.shank.length - leg.shank.mass * leg.shank.com / m;
  const double inner = std::acos((d1 * d1 + d2 * d2 - 0.09) / (2 * d1 * d2));
  for (Knee knee : {Knee::forward, Knee::backward}) {
    ReadoutSetup setup;
    setup.knee = knee;
    EXPECT_NEAR(value(leg_readouts(leg, {"touchdown_inner_knee"}, setup), 0), inner, 1e-9);
  }
}

TEST(LegReadouts, NearlyMasslessKneeTorqueIsTheLegForceTimesTheKneesLever) {
  // With (nearly) massless segments the hip is the CoG and the knee torque holds the leg force
  // F = k (l0 - l) along the hip-foot line: tau = F h, h = sqrt(s^2 - l^2 / 4) the knee's
  // distance from that line for equal segments s. The SLIP stance of the same hop gives F(l).
  const LegParams leg = light(1e-2, Knee::backward);
  HybridModel slip = slip_model();
  const std::unique_ptr<StepData> slip_data = slip.make_data();
  const double m = slip.mass(), y = 0.7, vx = std::sqrt(2 * (50 - m * g * y) / m);
  TrajectoryResult run = run_trajectory(
      slip, *slip_data, {0, y, vx}, [](int, const Apex&) { return 10 * deg; }, 1, FlatTerrain(0),
      1e-5);
  ASSERT_TRUE(run.ok);
  const auto &l = run.trace.column("l"), &F = run.trace.column("F_leg");
  double peak = 0;
  for (std::size_t i = 0; i < l.size(); ++i)
    peak = std::max(peak, F[i] * std::sqrt(0.04 - 0.25 * l[i] * l[i]));
  auto r =
      leg_readouts(leg, {"fig5_peak_torque", "fig5_flexion", "fig5_extension", "fig5_hysteresis"});
  EXPECT_NEAR(value(r, 0), peak, 0.02 * peak);
  EXPECT_GT(value(r, 1), 0.2);  // the knee bends under load
  EXPECT_LT(value(r, 3), 0.01);
}

TEST(LegReadouts, FlexionIsPositiveForEitherKnee) {
  for (Knee knee : {Knee::forward, Knee::backward}) {
    ReadoutSetup setup;
    setup.knee = knee;
    auto r = leg_readouts(leg_preset("paper"), {"fig5_flexion", "fig5_extension"}, setup);
    EXPECT_GT(value(r, 0), 0.2) << knee_name(knee);
    EXPECT_GT(value(r, 1), 0.0) << knee_name(knee);
    EXPECT_LT(value(r, 1), value(r, 0)) << knee_name(knee);
  }
}

TEST(LegReadouts, Fig3cUsesTheBackwardKneeWhateverTheSetup) {
  ReadoutSetup forward, backward;
  forward.knee = Knee::forward;
  backward.knee = Knee::backward;
  forward.fig3c_n_heights = backward.fig3c_n_heights = 40;
  const LegParams leg = leg_preset("paper");
  EXPECT_EQ(value(leg_readouts(leg, {"fig3c_speed_35"}, forward), 0),
            value(leg_readouts(leg, {"fig3c_speed_35"}, backward), 0));
}

// Runs the first four hops of Fig. 4 with the energy step dE at the fourth, dead-beat planned.
bool four_hops(const LegParams& leg, double dE, double* l0_plus) {
  SlipicParams p;
  p.leg = leg;
  HybridModel model = slipic_model(p);
  const std::unique_ptr<StepData> data = model.make_data();
  const PolylineTerrain terrain = step_terrain(
      {{0, 0}, {1.25, -0.08}, {2.65, 0.08}, {3.65, 0.02}, {4.85, 0.05}, {6.35, -0.08}});
  PlannerOptions options;
  options.alpha_min = 0.5 * deg;
  options.alpha_max = 45 * deg;
  DeadbeatPlanner planner(std::make_shared<HybridModel>(model), options);
  CommandEntry first, fourth;
  first.y = 0.5;
  first.vx = 2.5;
  fourth.hop = 4;
  fourth.dE = dE;
  try {
    TrajectoryResult run = run_trajectory(
        model, *data, {0, 0.5, 2.5},
        planned_command_law(planner, CommandSequence({first, fourth}), terrain), 4, terrain, 0.05);
    if (run.ok) *l0_plus = run.steps.back().l0_stance;
    return run.ok;
  } catch (const InputError&) {
    return false;
  }
}

TEST(LegReadouts, TheFig4EnergyStepIsTheLargestTheFourthStanceStores) {
  const LegParams leg = leg_preset("paper");
  const double step = value(leg_readouts(leg, {"fig4_energy_step"}), 0);
  double l0_plus = 0;
  EXPECT_TRUE(four_hops(leg, step - 0.05, &l0_plus));
  EXPECT_FALSE(four_hops(leg, step + 0.05, &l0_plus));
  // The limit is the leg's reach less SLIPic's reach margin: l0+ = l0- + dl comes that close to
  // the stretched leg.
  EXPECT_TRUE(four_hops(leg, step, &l0_plus));
  EXPECT_NEAR(l0_plus, leg_length_range(leg).l_max - SlipicParams{}.reach_margin, 2e-3);
}

TEST(LegReadouts, NoLegThatStoresTheFig4StepHasA120DegreeKneeAtTouchdown) {
  // foot - CoG is a two-link chain d1 e1 + d2 e2 (the inner knee angle theta between the links),
  // so at |foot - CoG| = l0: l0^2 = d1^2 + d2^2 - 2 d1 d2 cos(theta), with the reach R = d1 + d2.
  // For a given reach theta is largest for d1 = d2: cos(theta) >= 1 - 2 l0^2 / R^2. The 11.5 J
  // step needs l0+ = l0 + dl <= R with k dl^2 / 2 >= 11.5 J, so R >= 0.30 + sqrt(23 / 4000) and
  // theta <= 105.9 deg, whatever the masses and lengths: the paper's 120 deg is out of reach.
  const double l0 = 0.30, R_step = l0 + std::sqrt(2 * 11.5 / 4000);
  const double theta_step = std::acos(1 - 2 * l0 * l0 / (R_step * R_step));
  EXPECT_NEAR(theta_step / deg, 105.9, 0.05);
  int storing = 0;
  for (double thigh_mass : {0.1, 1.8})
    for (double shank_length : {0.22, 0.28})
      for (double thigh_length : {0.17, 0.25}) {
        LegParams leg = with_leg_coordinate(leg_preset("paper"), "thigh.mass", thigh_mass);
        leg = with_leg_coordinate(leg, "shank.length", shank_length);
        leg = with_leg_coordinate(leg, "thigh.length", thigh_length);
        const std::vector<Readout> r =
            leg_readouts(leg, {"touchdown_inner_knee", "fig4_energy_step"});
        const double R = leg_length_range(leg).l_max;
        EXPECT_LE(r[0].value, std::acos(1 - 2 * l0 * l0 / (R * R)) + 1e-9);
        if (r[1].value >= 11.5) {
          ++storing;
          EXPECT_LT(r[0].value, theta_step);
        }
      }
  EXPECT_GT(storing, 0);  // the claim was put to the test
}

TEST(LegReadouts, ALegThatCannotStandIsAResultNotAnError) {
  LegParams leg = leg_preset("paper");
  leg.thigh.length = leg.shank.length = 0.12;  // cannot reach l0 = 0.30 m
  leg.thigh.com = leg.shank.com = 0.05;
  auto r = leg_readouts(leg, {"fig2_alpha", "fig5_peak_torque"});
  EXPECT_TRUE(std::isnan(r[0].value));
  EXPECT_NE(r[0].note.find("l0"), std::string::npos) << r[0].note;
  EXPECT_TRUE(std::isnan(r[1].value));
}

TEST(LegReadouts, BadInputNamesTheParameter) {
  try {
    leg_readouts(leg_preset("paper"), {"fig9_speed"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("targets must be names of hoplab's targets (fig2_alpha", 0), 0u)
        << e.what();
  }
  ReadoutSetup setup;
  setup.fig3c_n_alpha = 1;
  EXPECT_THROW(leg_readouts(leg_preset("paper"), {"fig2_alpha"}, setup), InputError);
  setup = {};
  setup.sim_dt = 0.01;
  try {
    validate(setup);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "sim_dt must be in (0, 1e-3], got 0.01");
  }
}

TEST(LegTargets, ResidualsCountTolerancesOnTheWrongSide) {
  LegTarget equal{"t", "", "", "m", 1.0, 0.5, TargetSense::equal};
  EXPECT_DOUBLE_EQ(target_residual(equal, 1.25), 0.5);
  EXPECT_DOUBLE_EQ(target_residual(equal, 0.5), -1.0);
  LegTarget least = equal;
  least.sense = TargetSense::at_least;
  EXPECT_DOUBLE_EQ(target_residual(least, 3), 0);
  EXPECT_DOUBLE_EQ(target_residual(least, 0), -2);
  LegTarget most = equal;
  most.sense = TargetSense::at_most;
  EXPECT_DOUBLE_EQ(target_residual(most, 0), 0);
  EXPECT_DOUBLE_EQ(target_residual(most, 2), 2);
  EXPECT_TRUE(std::isnan(target_residual(equal, NAN)));
  EXPECT_TRUE(target_met(-1.0));
  EXPECT_FALSE(target_met(1.0001));
  EXPECT_FALSE(target_met(NAN));
}

TEST(LegTargets, TheCatalogueHoldsThePapersValues) {
  EXPECT_NEAR(paper_target("fig2_alpha").paper, 17.8 * deg, 1e-15);
  EXPECT_EQ(paper_target("fig2_l0_plus").paper, 0.336);
  EXPECT_EQ(paper_target("fig3c_speed_50").paper, 3.52);
  EXPECT_EQ(paper_target("fig4_energy_step").sense, TargetSense::at_least);
  EXPECT_EQ(paper_target("fig5_hysteresis").sense, TargetSense::at_most);
  for (const LegTarget& t : paper_targets()) EXPECT_GT(t.tolerance, 0) << t.name;
}

}  // namespace
}  // namespace hoplab
