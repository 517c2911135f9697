// The simulated leg under the SLIPic controller (paper sec. III.A, Fig. 2): equivalence with
// SLIPic, energy, bad input and divergence.
#include "hoplab/sim/leg_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "support/step_once.hpp"

namespace hoplab {
namespace {

const Apex kFig2Apex{0, 0.5, 2.5};

// SLIPic's periodic alpha at the Fig. 2 apex for the default leg (its smallest solution).
double periodic_alpha_fig2() {
  static const double alpha = [] {
    HybridModel slipic = slipic_model(equivalent_slipic(LegSimParams{}));
    const std::unique_ptr<StepData> slipic_data = slipic.make_data();
    return periodic_alpha(slipic, *slipic_data, kFig2Apex, 0.05, 0.6, FlatTerrain(0)).at(0).value;
  }();
  return alpha;
}

LegSimResult fig2_run(double dt) {
  LegSimParams params;
  params.dt = dt;
  LegSim sim(params);
  return sim.run(kFig2Apex, periodic_alpha_fig2(), 5, FlatTerrain(0));
}

// Largest distance between the simulated CoG and a SLIPic trajectory interpolated in time.
double distance_to(const Trace& sim, const std::vector<double>& rt, const std::vector<double>& rx,
                   const std::vector<double>& ry) {
  const auto &t = sim.column("t"), &x = sim.column("cog_x"), &y = sim.column("cog_y");
  double worst = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    while (j + 2 < rt.size() && rt[j + 1] < t[i]) ++j;
    const double w = rt[j + 1] > rt[j] ? (t[i] - rt[j]) / (rt[j + 1] - rt[j]) : 1.0;
    worst = std::max(worst, std::hypot(x[i] - (rx[j] + w * (rx[j + 1] - rx[j])),
                                       y[i] - (ry[j] + w * (ry[j + 1] - ry[j]))));
  }
  return worst;
}

// Each hop against SLIPic from the same apex: the trace's own reference columns are checked
// against a SLIPic step run here.
double per_hop_deviation(const LegSimResult& r) {
  HybridModel slipic = slipic_model(equivalent_slipic(LegSimParams{}));
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  double worst = 0;
  Apex apex = kFig2Apex;
  double t0 = 0;
  for (const HopRecord& hop : r.hops) {
    Trace ref(slipic.trajectory_columns());
    StepRecorder recorder{&ref, 1e-4, t0, true};
    const StepResult s = slipic.step(*slipic_data, apex, hop.command, FlatTerrain(0), &recorder);
    EXPECT_TRUE(s.ok);
    Trace rows(legsim_trace_columns(), legsim_trace_units());
    const auto& hops = r.trace.column("hop");
    for (std::size_t i = 0; i < hops.size(); ++i) {
      if (hops[i] != &hop - r.hops.data() + 1) continue;
      std::vector<double> row;
      for (std::size_t c = 0; c < r.trace.column_count(); ++c) row.push_back(r.trace.column(c)[i]);
      rows.push(row);
    }
    worst = std::max(worst, distance_to(rows, ref.column("t"), ref.column("x"), ref.column("y")));
    t0 += hop.step.stance_time + hop.step.flight_time;
    apex = hop.step.apex;
  }
  return worst;
}

TEST(LegSim, EachHopFollowsSlipicWithin2mmAtFirstOrderInDt) {
  const LegSimResult fine = fig2_run(1e-4), coarse = fig2_run(2e-4);
  ASSERT_TRUE(fine.ok) << fine.detail;
  ASSERT_TRUE(coarse.ok) << coarse.detail;
  ASSERT_EQ(fine.hops.size(), 5u);
  const double d_fine = per_hop_deviation(fine), d_coarse = per_hop_deviation(coarse);
  std::printf("per-hop CoG deviation from SLIPic: %.3g m at dt 1e-4, %.3g m at dt 2e-4\n", d_fine,
              d_coarse);
  EXPECT_LT(d_fine, 2e-3);
  const double order = std::log2(d_coarse / d_fine);
  EXPECT_GT(order, 0.7);
  EXPECT_LT(order, 1.4);
  // The trace's reference columns are the same SLIPic hops.
  const auto &x = fine.trace.column("cog_x"), &rx = fine.trace.column("cog_ref_x");
  const auto &y = fine.trace.column("cog_y"), &ry = fine.trace.column("cog_ref_y");
  double column_deviation = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    column_deviation = std::max(column_deviation, std::hypot(x[i] - rx[i], y[i] - ry[i]));
  EXPECT_NEAR(column_deviation, d_fine, 1e-4);
}

TEST(LegSim, FiveHopTrajectoryConvergesToSlipicAtFirstOrder) {
  // The whole 5-hop path against one SLIPic trajectory from the same start: the periodic orbit
  // is unstable (slope > 1), so per-hop errors grow from hop to hop; the deviation still falls
  // linearly with dt.
  HybridModel slipic = slipic_model(equivalent_slipic(LegSimParams{}));
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  const double alpha = periodic_alpha_fig2();
  const TrajectoryResult ref = run_trajectory(
      slipic, *slipic_data, kFig2Apex, [alpha](int, const Apex&) { return alpha; }, 5,
      FlatTerrain(0), 1e-4);
  ASSERT_TRUE(ref.ok);
  const auto &rt = ref.trace.column("t"), &rx = ref.trace.column("x"), &ry = ref.trace.column("y");
  const double d1 = distance_to(fig2_run(2e-4).trace, rt, rx, ry);
  const double d2 = distance_to(fig2_run(1e-4).trace, rt, rx, ry);
  const double d3 = distance_to(fig2_run(5e-5).trace, rt, rx, ry);
  std::printf("5-hop CoG deviation from SLIPic: %.3g m (dt 2e-4), %.3g m (1e-4), %.3g m (5e-5)\n",
              d1, d2, d3);
  EXPECT_NEAR(std::log2(d1 / d2), 1.0, 0.3);
  EXPECT_NEAR(std::log2(d2 / d3), 1.0, 0.3);
}

TEST(LegSim, SlipicEnergyStaysWithinOnePercentOverFiveHops) {
  const LegSimResult r = fig2_run(1e-4);
  ASSERT_TRUE(r.ok) << r.detail;
  const auto &Ek = r.trace.column("E_kin_cog"), &Ep = r.trace.column("E_pot");
  const auto& Es = r.trace.column("E_spring");
  const double E0 = Ek[0] + Ep[0] + Es[0];
  double lo = E0, hi = E0;
  for (std::size_t i = 0; i < Ek.size(); ++i) {
    lo = std::min(lo, Ek[i] + Ep[i] + Es[i]);
    hi = std::max(hi, Ek[i] + Ep[i] + Es[i]);
  }
  std::printf("E_kin_cog + E_pot + E_spring in [%.4f, %.4f] J (band %.3g %%)\n", lo, hi,
              100 * (hi - lo) / E0);
  EXPECT_LT((hi - lo) / E0, 0.01);
  // Each touchdown's loss is the kinetic energy the leg's impact map (eq. 15) takes from the
  // pre-impact CoG velocity, to the few 1e-6 by which the simulated leg's touchdown posture
  // (tracked in flight) differs from the commanded alpha.
  const LegSimParams params;
  for (const HopRecord& hop : r.hops) {
    const Vec2 v_minus(hop.step.touchdown.vx, hop.step.touchdown.vy);
    const Vec2 v_plus = cog_impact_map(params.leg, hop.command.alpha, params.l0) * v_minus;
    const double loss =
        0.5 * params.leg.total_mass() * (v_minus.squaredNorm() - v_plus.squaredNorm());
    EXPECT_GT(hop.step.loss, 0);
    EXPECT_NEAR(hop.step.loss, loss, 1e-4 * loss);
  }
}

TEST(LegSim, ATerrainWithoutAProfileIsMetThroughItsSamples) {
  // A terrain given only as h(x) (a Lua function) is sampled every millimetre: a 5 cm platform
  // under the first touchdown is met 5 cm higher.
  class Platform final : public Terrain {
   public:
    double height(double x) const override { return x > 0.3 && x < 1.0 ? 0.05 : 0.0; }
  } platform;
  LegSimParams params;
  LegSim sim(params);
  const LegSimResult r = sim.run(kFig2Apex, periodic_alpha_fig2(), 1, platform);
  ASSERT_FALSE(r.hops.empty());
  EXPECT_NEAR(r.hops[0].step.touchdown.foot_y, 0.05, 2e-4);
}

TEST(LegSim, APlannedStiffnessOfTheRectifiedSpringIsTheOneItsSlipicModelUses) {
  // c_rot = 100 N m/rad is a stiffness at rest of 5714 N/m; a hop commanded at k = 5000 N/m must
  // run both the ODE leg and SLIPic with that k (one spring law), so they land on the same apex.
  LegSimParams params;
  params.spring.kind = SpringKind::rectified;
  params.spring.c_rot = 100.0;
  LegSim sim(params);
  HybridModel slipic = slipic_model(equivalent_slipic(params));
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  StepCommand command;
  command.alpha = 18 * M_PI / 180;
  command.k = 5000;
  const LegSimResult r = sim.run(
      kFig2Apex, [&](int, const Apex&) { return command; }, 1, FlatTerrain(0));
  const StepResult s = slipic.step(*slipic_data, kFig2Apex, command, FlatTerrain(0));
  ASSERT_TRUE(r.ok) << r.detail;
  ASSERT_TRUE(s.ok) << s.detail;
  EXPECT_NEAR(r.hops[0].step.apex.y, s.apex.y, 2e-3);
  // The stiffness really is the commanded one: at the model's own stiffness SLIPic lands higher.
  StepCommand model_k = command;
  model_k.k.reset();
  EXPECT_GT(
      std::abs(slipic.step(*slipic_data, kFig2Apex, model_k, FlatTerrain(0)).apex.y - s.apex.y),
      2e-2);
}

TEST(LegSim, TwoSimulationsOnTwoThreadsAtOnceGiveTheSerialResult) {
  // Each ODE world steps with its own threading implementation and the foot contact is closed
  // form, so no ODE state is shared between simulations.
  const PolylineTerrain terrain = step_terrain({{0, 0}, {1.25, -0.08}, {2.65, 0.08}});
  auto apexes = [&terrain] {
    LegSim sim(LegSimParams{});
    std::vector<double> y;
    for (double alpha : {0.30, 0.32, 0.34})
      y.push_back(sim.run(kFig2Apex, alpha, 2, terrain).hops.back().step.apex.y);
    return y;
  };
  const std::vector<double> serial = apexes();
  std::vector<double> a, b;
  std::thread first([&] { a = apexes(); }), second([&] { b = apexes(); });
  first.join();
  second.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

TEST(LegSim, AFootOnARisersFaceSlidesDownIt) {
  // SLIPic (edges allowed) puts the foot on the face of a 5 cm riser 1 cm before its level-ground
  // foothold; the ODE leg's foot sphere meets the same face one radius earlier. The face's
  // normal is horizontal: the leg pushes into it, friction holds at most mu times that push, and
  // the foot slides down the face, never into it.
  const double alpha = periodic_alpha_fig2();
  SlipicParams slipic_params = equivalent_slipic(LegSimParams{});
  slipic_params.edge.allow_edge_contact = true;
  HybridModel slipic = slipic_model(slipic_params);
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  StepCommand command;
  command.alpha = alpha;
  const double riser =
      slipic.step(*slipic_data, kFig2Apex, command, FlatTerrain(0)).touchdown.foot_x - 0.01;
  const PolylineTerrain step_up = step_terrain({{0, 0}, {riser, 0.05}});
  const StepResult planned = slipic.step(*slipic_data, kFig2Apex, command, step_up);
  ASSERT_TRUE(planned.ok) << planned.detail;
  ASSERT_NEAR(planned.touchdown.foot_x, riser, 1e-12);
  LegSimParams params;
  params.trace_dt = 0;
  LegSim sim(params);
  const LegSimResult r = sim.run(kFig2Apex, alpha, 1, step_up);
  ASSERT_FALSE(r.hops.empty());
  const HopRecord& hop = r.hops[0];
  EXPECT_TRUE(hop.edge_contact);
  EXPECT_NEAR(hop.step.touchdown.foot_x, riser - 1e-3, 1e-6);
  EXPECT_NEAR(hop.step.touchdown.foot_y, planned.touchdown.foot_y, 2e-3);
  EXPECT_GT(hop.slipping_steps, 10);
  EXPECT_LE(hop.max_friction_ratio, params.mu * (1 + 1e-6));
  const auto &phase = r.trace.column("phase"), &fx = r.trace.column("foot_x"),
             &fy = r.trace.column("foot_y");
  double lowest = hop.step.touchdown.foot_y;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] != 1 || fy[i] > 0.05) continue;
    EXPECT_LE(fx[i], riser - params.foot_radius + 1e-6) << "inside the riser at row " << i;
    lowest = std::min(lowest, fy[i]);
  }
  EXPECT_LT(lowest, hop.step.touchdown.foot_y - 1e-3);  // slid down the face
  // On level ground the same hop is no edge contact and does not slide.
  const LegSimResult level = sim.run(kFig2Apex, alpha, 1, FlatTerrain(0));
  EXPECT_FALSE(level.hops[0].edge_contact);
  EXPECT_EQ(level.hops[0].slipping_steps, 0);
}

TEST(LegSim, ACogThatEntersAWallIsAFall) {
  // A wall 0.7 m ahead, higher than the hop: the leg runs into it (the 1e6 m wall).
  for (double height : {0.48, 1e6}) {
    LegSim sim(LegSimParams{});
    const LegSimResult r = sim.run(kFig2Apex, 0.32, 3, step_terrain({{0, 0}, {0.7, height}}));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.failure, Failure::fall) << r.detail;
    EXPECT_NE(r.detail.find("entered the ground"), std::string::npos) << r.detail;
  }
}

// A run at the periodic alpha whose command for hop 3 (asked at hop 2's lift-off) is `third`.
LegSimResult run_with_third_hop(const std::function<StepCommand()>& third, int steps = 4) {
  LegSim sim(LegSimParams{});
  const double alpha = periodic_alpha_fig2();
  CommandLaw law = [&](int hop, const Apex&) {
    if (hop == 3) return third();
    StepCommand c;
    c.alpha = alpha;
    return c;
  };
  return sim.run(kFig2Apex, law, steps, FlatTerrain(0));
}

TEST(LegSim, ACommandThatFailsAtHopKKeepsHopsOneToKMinusOneAndEveryRow) {
  const LegSimResult two = run_with_third_hop({}, 2);
  ASSERT_TRUE(two.ok) << two.detail;
  const std::function<StepCommand()> no_plan = []() -> StepCommand {
    throw CommandFailure(Failure::infeasible, "planner: no alpha reaches the target");
  };
  const std::function<StepCommand()> too_much_energy = [] {
    StepCommand c;
    c.alpha = periodic_alpha_fig2();
    c.dE = -1e3;  // more than the impact loss to take out: refused at hop 3's touchdown
    return c;
  };
  for (const auto& [third, failure] : {std::pair{no_plan, Failure::infeasible},
                                       std::pair{too_much_energy, Failure::command_error}}) {
    const LegSimResult r = run_with_third_hop(third);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.failure, failure) << r.detail;
    EXPECT_EQ(r.hop, 3);
    EXPECT_EQ(r.detail.rfind("hop 3: ", 0), 0u) << r.detail;
    ASSERT_EQ(r.hops.size(), 3u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(r.hops[i].step.ok);
      EXPECT_EQ(r.hops[i].step.apex.y, two.hops[i].step.apex.y);
    }
    EXPECT_FALSE(r.hops[2].step.ok);
    // The rows of hops 1 and 2 are those of the two-hop run (which adds a row at its last apex).
    const std::size_t rows = two.trace.row_count() - 1;
    ASSERT_GE(r.trace.row_count(), rows);
    for (std::size_t i = 0; i < rows; i += 50)
      EXPECT_EQ(r.trace.column("cog_y")[i], two.trace.column("cog_y")[i]) << i;
  }
}

TEST(LegSim, CtrlCEndsTheRunAsAResultWithTheHopsDone) {
  const LegSimResult r = run_with_third_hop([] {
    request_interrupt();  // Ctrl-C at hop 2's lift-off
    StepCommand c;
    c.alpha = periodic_alpha_fig2();
    return c;
  });
  clear_interrupt();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::interrupted);
  EXPECT_STREQ(failure_name(r.failure), "interrupted");
  EXPECT_EQ(r.hop, 2);
  ASSERT_EQ(r.hops.size(), 2u);
  EXPECT_TRUE(r.hops[0].step.ok);
  EXPECT_GT(r.trace.row_count(), 500u);
}

// The backward knee at 35 J from a 0.5 m apex (the case): l0+ = 0.354 m, close to the
// leg's 0.356 m reach (closer than the default reach margin allows: here it is 0).
Apex backward_apex(double E) {
  const double m = 5.4, g = 9.81;
  return {0, 0.5, std::sqrt(2 * (E - m * g * 0.5) / m)};
}
LegSimParams backward_knee() {
  LegSimParams params;
  params.leg.knee = Knee::backward;
  params.reach_margin = 0;
  return params;
}

// What a motor of stall torque T and no-load speed W gives at joint rate w driving (tau w > 0):
// T (1 - |w| / W), none past W; braking: T.
double motor_available(double T, double W, double tau, double w) {
  return tau * w > 0 ? T * std::max(0.0, 1 - std::abs(w) / W) : T;
}

TEST(LegSim, NearTheStraightKneeTheMotorsSaturateAndTheLiftOffComesEarly) {
  // Near its reach the eq. 12 demand grows without bound in the last milliseconds, with the
  // knee extending fast; the motors (150 N m, 60 rad/s) give what they can, the ground lets go
  // early and the apex comes out low against SLIPic.
  const double alpha = 8 * M_PI / 180;
  const Apex start = backward_apex(35);
  LegSimParams every_step = backward_knee();
  every_step.trace_dt = 0;
  const LegSimResult r = LegSim(every_step).run(start, alpha, 1, FlatTerrain(0));
  ASSERT_TRUE(r.ok) << r.detail;
  const HopRecord& hop = r.hops[0];
  StepCommand command;
  command.alpha = alpha;
  const StepResult slipic = test::step_once(slipic_model(equivalent_slipic(backward_knee())), start,
                                            command, FlatTerrain(0));
  EXPECT_TRUE(hop.early_liftoff);
  EXPECT_GT(hop.saturated_steps, 0);
  EXPECT_GT(slipic.apex.y - hop.step.apex.y, 1e-3);
  // The trace's torques are what the motors gave: never beyond their torque-speed line, and on
  // it while saturated.
  const auto &hip = r.trace.column("tau_hip"), &knee = r.trace.column("tau_knee");
  const auto &hip_rate = r.trace.column("phi_hip_rate"),
             &knee_rate = r.trace.column("phi_knee_rate");
  double closest = INFINITY;
  for (std::size_t i = 0; i < hip.size(); ++i) {
    const double hip_room = motor_available(150, 60, hip[i], hip_rate[i]) - std::abs(hip[i]);
    const double knee_room = motor_available(150, 60, knee[i], knee_rate[i]) - std::abs(knee[i]);
    EXPECT_GE(hip_room, -1e-9) << i;
    EXPECT_GE(knee_room, -1e-9) << i;
    closest = std::min({closest, hip_room, knee_room});
  }
  EXPECT_LT(closest, 1e-9);
  // With unlimited motors the demand runs far past 150 N m.
  LegSimParams unlimited = backward_knee();
  unlimited.actuators.hip = unlimited.actuators.knee = {INFINITY, INFINITY};
  const LegSimResult free = LegSim(unlimited).run(start, alpha, 1, FlatTerrain(0));
  EXPECT_GT(free.hops[0].peak_torque, 150);
  EXPECT_EQ(free.hops[0].saturated_steps, 0);
  // The same leg at 30 J lifts off at l0+ and its motors never saturate.
  const LegSimResult calm =
      LegSim(backward_knee()).run(backward_apex(30), alpha, 1, FlatTerrain(0));
  ASSERT_TRUE(calm.ok) << calm.detail;
  EXPECT_FALSE(calm.hops[0].early_liftoff);
  EXPECT_EQ(calm.hops[0].saturated_steps, 0);
  // With on_saturation = fail the demand beyond the motors is a failure.
  LegSimParams limited = backward_knee();
  limited.actuators.on_saturation = OnSaturation::fail;
  const LegSimResult saturated = LegSim(limited).run(start, alpha, 1, FlatTerrain(0));
  EXPECT_EQ(saturated.failure, Failure::torque_saturated) << saturated.detail;
  EXPECT_STREQ(failure_name(saturated.failure), "torque_saturated");
  EXPECT_TRUE(LegSim(limited).run(backward_apex(30), alpha, 1, FlatTerrain(0)).ok);
  // With the default reach margin the rest length that close to the reach is refused.
  LegSimParams kept_off = backward_knee();
  kept_off.reach_margin = LegSimParams{}.reach_margin;
  EXPECT_EQ(LegSim(kept_off).run(start, alpha, 1, FlatTerrain(0)).failure, Failure::beyond_reach);
}

TEST(LegSim, FrictionIsNotJudgedAsTheNormalForceFadesAtLiftOff) {
  // At small steps the last stance step has a nearly zero normal force: any tangential force
  // would read as slipping. The foot on level ground does not slip.
  LegSimParams fine = backward_knee();
  fine.dt = 2e-5;
  const LegSimResult r = LegSim(fine).run(backward_apex(35), 8 * M_PI / 180, 1, FlatTerrain(0));
  ASSERT_TRUE(r.ok) << r.detail;
  EXPECT_EQ(r.hops[0].slipping_steps, 0);
  EXPECT_LT(r.hops[0].max_friction_ratio, 1);
}

TEST(LegSim, ARestLengthBeyondReachOrNoneAtAllHasItsOwnFailure) {
  // At 40 J the backward knee's l0+ lies beyond its 0.356 m reach.
  const LegSimResult far = LegSim(backward_knee()).run(backward_apex(40), 0.14, 1, FlatTerrain(0));
  EXPECT_EQ(far.failure, Failure::beyond_reach) << far.detail;
  EXPECT_NE(far.detail.find("lies beyond the leg's reach 0.3555"), std::string::npos) << far.detail;
  // A rectified spring of 0.152 m segments is 0.32 rad from stretched at l0 = 0.3 m and stores
  // c_rot 0.32^2 / 2 = 0.12 J at most, far less than the impact loss: no rest length exists.
  LegSimParams short_knee;
  short_knee.spring.kind = SpringKind::rectified;
  short_knee.spring.s_seg = 0.152;
  const LegSimResult none = LegSim(short_knee).run(kFig2Apex, 0.32, 1, FlatTerrain(0));
  EXPECT_EQ(none.failure, Failure::no_rest_length) << none.detail;
  EXPECT_EQ(none.detail.find("nan"), std::string::npos) << none.detail;
}

TEST(LegSim, BadInputIsAnError) {
  LegSimParams tiny_step;
  tiny_step.dt = 1e-6;
  tiny_step.trace_dt = 0;
  try {
    LegSim(tiny_step).run(kFig2Apex, 0.3, 100000, FlatTerrain(0));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dt must be large enough that the trace fits in 2 GB"),
              std::string::npos)
        << e.what();
  }
  for (double dt : {0.0, -1e-4, 0.02, double(NAN), 1e-9, 1e-200}) {
    LegSimParams params;
    params.dt = dt;
    EXPECT_THROW(LegSim{params}, InputError) << dt;
  }
  LegSimParams unreachable;
  unreachable.l0 = 0.5;
  EXPECT_THROW(LegSim{unreachable}, InputError);
  LegSim sim(LegSimParams{});
  EXPECT_THROW(sim.run(kFig2Apex, 2.0, 1, FlatTerrain(0)), InputError);
  EXPECT_THROW(sim.run(kFig2Apex, 0.3, 0, FlatTerrain(0)), InputError);
  EXPECT_THROW(sim.run({0, 0.5, -1}, 0.3, 1, FlatTerrain(0)), InputError);
}

TEST(LegSim, TerrainNeverMetAndLowApexAreFailures) {
  LegSimParams params;
  params.flight_horizon = 0.5;
  LegSim sim(params);
  const LegSimResult never = sim.run(kFig2Apex, 0.3, 1, FlatTerrain(-100));
  EXPECT_FALSE(never.ok);
  EXPECT_EQ(never.failure, Failure::no_touchdown);
  EXPECT_GT(never.trace.row_count(), 100u);
  const LegSimResult low = sim.run({0, 0.1, 2.5}, 0.3, 1, FlatTerrain(0));
  EXPECT_FALSE(low.ok);
  EXPECT_EQ(low.failure, Failure::apex_below_touchdown);
}

TEST(LegSim, AnUnstableSimulationStopsAsDivergedAndKeepsItsTrace) {
  // Flight tracking far beyond what the step resolves (bandwidth 1e5 rad/s at dt = 10 ms): the
  // joint error of a swing grows a thousandfold a step. The swing starts from a running leg's
  // apex with a new alpha to turn to.
  const LegSimResult lead_in = LegSim(LegSimParams{}).run(kFig2Apex, 0.32, 1, FlatTerrain(0));
  ASSERT_TRUE(lead_in.end.has_value());
  LegSimParams params;
  params.dt = 1e-2;
  params.flight_bandwidth = 1e5;
  params.trace_dt = 0;
  LegSim sim(params);
  const CommandLaw turn = [](int, const Apex&) {
    StepCommand c;
    c.alpha = 0.2;
    return c;
  };
  const LegSimResult r = sim.run(lead_in.end->apex, turn, 3, FlatTerrain(0), &*lead_in.end);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::diverged) << r.detail;
  EXPECT_GT(r.trace.row_count(), 0u);
  for (double v : r.trace.column("cog_y")) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace hoplab
