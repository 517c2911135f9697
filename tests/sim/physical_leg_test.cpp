// The simulated leg as a physical robot: the foot against the ground in every phase, friction
// at touchdown, the swing's clearance, the energy books, and the return map of the leg that runs.
// Each check is against a computation of its own: the foot's distance to the terrain's polyline
// by brute force, the impulse of eq. 5 from the analytic leg, a finer time step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/presets.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/sim/legsim_step_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

// Signed distance of a point to the polyline lowered by r, minus r (the foot sphere's clearance),
// by brute force over every segment: negative inside the ground.
double sphere_clearance(const std::vector<TerrainVertex>& v, double r, const Vec2& p) {
  double best = INFINITY, ground = v.front().h - r;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const Vec2 a(v[i].x, v[i].h - r), b(v[i + 1].x, v[i + 1].h - r), d = b - a;
    const double w =
        d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + w * d)).norm());
    if (a.x() <= p.x() && p.x() < b.x()) ground = a.y() + (p.x() - a.x()) / d.x() * d.y();
  }
  if (p.x() >= v.back().x) ground = v.back().h - r;
  return (p.y() < ground ? -best : best) - r;
}

// The profile extended flat far beyond its ends (what the terrain is there).
std::vector<TerrainVertex> extended(const PolylineTerrain& terrain) {
  std::vector<TerrainVertex> v = terrain.vertices();
  v.insert(v.begin(), {v.front().x - 100, v.front().h});
  v.push_back({v.back().x + 100, v.back().h});
  return v;
}

TEST(PhysicalLeg, NoRowHasTheFootInsideTheGround) {
  // Random step terrains, energies and alphas; every row of every run, in flight as in stance.
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> height(0.45, 0.6), speed(1.5, 3.0), alpha(14, 22);
  LegSimParams params;
  params.trace_dt = 0;
  LegSim sim(params);
  int rows = 0, flight_rows = 0;
  for (int run = 0; run < 8; ++run) {
    const PolylineTerrain terrain = random_step_terrain(100 + run, 10, 0.3, 0.04);
    const std::vector<TerrainVertex> v = extended(terrain);
    const Apex start{0, height(random), speed(random)};
    const LegSimResult r = sim.run(start, alpha(random) * deg, 3, terrain);
    const auto &x = r.trace.column("foot_x"), &y = r.trace.column("foot_y");
    const auto& phase = r.trace.column("phase");
    for (std::size_t i = 0; i < x.size(); ++i, ++rows) {
      flight_rows += phase[i] == 0;
      ASSERT_GT(sphere_clearance(v, params.foot_radius, Vec2(x[i], y[i])), -2e-5)
          << "run " << run << " row " << i << " (" << failure_name(r.failure) << ")";
    }
  }
  EXPECT_GT(flight_rows, 10000);
  EXPECT_GT(rows, flight_rows);
}

// One hop of the default leg at the Fig. 2 gait with friction coefficient mu. A step of 1e-5 s
// keeps the stance's own forces out of the impact step's impulse (F dt holds the impulse and
// dt times the leg's spring force and gravity).
LegSimResult fig2_hop(double mu) {
  LegSimParams params;
  params.mu = mu;
  params.dt = 1e-5;
  return LegSim(params).run({0, 0.5, 2.5}, 18.5 * deg, 1, FlatTerrain(0));
}

TEST(PhysicalLeg, TheTouchdownImpulseSticksInsideTheConeAndSlidesOnIt) {
  // With ample friction the impulse is eq. 5's sticking impulse at the touchdown velocity (the
  // swing has brought the leg to rest in its posture); with mu below its ratio it slides, and
  // its ratio is mu.
  const LegSimResult stick = fig2_hop(10);
  ASSERT_TRUE(stick.ok) << stick.detail;
  const HopRecord& hop = stick.hops[0];
  const ImpactLoss eq5 = impact_loss(LegParams{}, hop.touchdown_alpha, hop.touchdown_length,
                                     hop.step.touchdown.vx, hop.step.touchdown.vy);
  const double sticking_ratio = std::abs(eq5.impulse.x()) / eq5.impulse.y();
  EXPECT_NEAR(hop.impact_friction_ratio, sticking_ratio, 0.01 * sticking_ratio);
  EXPECT_FALSE(hop.sliding_impact);
  // The ground's work over the hop is the collision's dissipation (the stance foot stays put).
  EXPECT_NEAR(hop.contact_work, -eq5.dissipated, 0.02 * eq5.dissipated);
  const double mu = 0.5 * sticking_ratio;
  const LegSimResult slide = fig2_hop(mu);
  ASSERT_FALSE(slide.hops.empty());
  EXPECT_TRUE(slide.hops[0].sliding_impact);
  EXPECT_NEAR(slide.hops[0].impact_friction_ratio, mu, 1e-6);
  EXPECT_GT(slide.hops[0].slipping_steps, 0);
}

TEST(PhysicalLeg, TheSwingFootClearsABlockAhead) {
  // The paper leg at its Fig. 3 gait (E = 35 J, alpha 12 deg): a flight of 0.09 s whose swing
  // passes a few millimetres above level ground. A 6 cm block under the middle of the swing:
  // the swing sees it, retracts, and passes it at the clearance, landing beyond it.
  LegSimParams params;
  params.leg = leg_preset("paper");
  params.trace_dt = 0;
  const Apex start{0, 0.3072, 2.633};
  const double alpha = 12 * deg;
  const LegSimResult level = LegSim(params).run(start, alpha, 2, FlatTerrain(0));
  ASSERT_TRUE(level.ok) << level.detail;
  const double middle =
      0.5 * (level.hops[0].step.liftoff.foot_x + level.hops[1].step.touchdown.foot_x);
  const double from = middle - 0.04, to = middle + 0.04;
  const PolylineTerrain block = step_terrain({{0, 0}, {from, 0.06}, {to, 0}});
  const LegSimResult r = LegSim(params).run(start, alpha, 2, block);
  ASSERT_TRUE(r.ok) << r.detail;
  EXPECT_EQ(r.hops[0].scuffs, 0);
  EXPECT_FALSE(r.hops[1].edge_contact);
  EXPECT_NEAR(r.hops[1].step.touchdown.foot_y, 0, 1e-6);
  const auto &x = r.trace.column("foot_x"), &y = r.trace.column("foot_y");
  const auto& phase = r.trace.column("phase");
  double over_block = INFINITY, over_level = INFINITY;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (phase[i] == 0 && x[i] > from - params.foot_radius && x[i] < to + params.foot_radius)
      over_block = std::min(over_block, y[i] - 0.06);
  for (std::size_t i = 0; i < level.trace.row_count(); ++i) {
    const double xi = level.trace.column("foot_x")[i];
    if (level.trace.column("phase")[i] == 0 && xi > from && xi < to)
      over_level = std::min(over_level, level.trace.column("foot_y")[i]);
  }
  EXPECT_GT(over_block, 0.5 * params.clearance);
  // Without the block the same swing passes lower than the block's top: the retraction is the
  // terrain's doing.
  EXPECT_LT(over_level, 0.06);
}

// Five hops of the Fig. 2 gait at time step dt.
LegSimResult fig2_run(double dt) {
  LegSimParams params;
  params.dt = dt;
  return LegSim(params).run({0, 0.5, 2.5}, 18.5 * deg, 5, FlatTerrain(0));
}

TEST(PhysicalLeg, TheEnergyResidualIsFirstOrderInDtAndUnderOnePercentAtTheDefault) {
  // Each hop: change of kinetic plus potential energy = actuator work + ground work + residual;
  // the residual is the integrator's error, so it halves with dt.
  double residual[3] = {0, 0, 0}, work = 0;
  const double steps[3] = {2e-4, 1e-4, 5e-5};
  for (int k = 0; k < 3; ++k) {
    const LegSimResult r = fig2_run(steps[k]);
    ASSERT_TRUE(r.ok) << r.detail;
    for (const HopRecord& hop : r.hops) {
      residual[k] = std::max(residual[k], std::abs(hop.energy_residual));
      if (k == 1) work = std::max(work, std::abs(hop.actuator_work));
    }
  }
  std::printf("largest |energy residual| per hop: %.4g J (dt 2e-4), %.4g J (1e-4), %.4g J (5e-5)\n",
              residual[0], residual[1], residual[2]);
  EXPECT_NEAR(std::log2(residual[0] / residual[1]), 1.0, 0.25);
  EXPECT_NEAR(std::log2(residual[1] / residual[2]), 1.0, 0.25);
  EXPECT_LT(residual[1], 0.01 * work);
}

// n steps of a model from `start` at alpha: the apexes after each.
std::vector<Apex> iterate(const StepModel& model, StepData& data, Apex start, double alpha, int n) {
  std::vector<Apex> apexes;
  StepCommand command;
  command.alpha = alpha;
  for (int i = 0; i < n; ++i) {
    const StepResult s = model.step(data, start, command, FlatTerrain(0));
    if (!s.ok) break;
    apexes.push_back(s.apex);
    start = s.apex;
  }
  return apexes;
}

// Largest difference between each step of the continuous map and the reset map's step from the
// same apex, over n steps from `start`; infinite when the continuous map fails.
double reset_gap(const LegSimParams& params, const Apex& start, double alpha, int n) {
  LegSimStepModel continuous(params, LegReturnMap::continuous), reset(params, LegReturnMap::reset);
  const std::unique_ptr<StepData> continuous_data = continuous.make_data();
  const std::vector<Apex> running = iterate(continuous, *continuous_data, start, alpha, n);
  if (static_cast<int>(running.size()) < n) return INFINITY;
  double gap = 0;
  for (int i = 0; i < n; ++i) {
    const Apex from = i == 0 ? start : running[i - 1];
    const std::vector<Apex> one = iterate(reset, *reset.make_data(), from, alpha, 1);
    gap = one.empty() ? INFINITY : std::max(gap, std::abs(one[0].y - running[i].y));
  }
  return gap;
}

TEST(PhysicalLeg, IteratingTheContinuousMapIsARunAndTheResetMapAgreesOnlyWhenTheSwingArrives) {
  LegSimParams params;
  const Apex start{0, 0.5, 2.5};
  const double alpha = 18.5 * deg;
  // The continuous map from an apex: one lead-in hop, then the leg as it left each hop. Each
  // step is a run of its own (its friction iteration starts afresh), so the run agrees to the
  // iteration's tolerance, not bit for bit.
  LegSim sim(params);
  const LegSimResult lead_in = sim.run(start, alpha, 1, FlatTerrain(0));
  ASSERT_TRUE(lead_in.end.has_value());
  const CommandLaw law = [alpha](int, const Apex&) {
    StepCommand c;
    c.alpha = alpha;
    return c;
  };
  const LegSimResult run = sim.run(start, law, 4, FlatTerrain(0), &*lead_in.end);
  ASSERT_TRUE(run.ok) << run.detail;
  LegSimStepModel continuous(params, LegReturnMap::continuous);
  const std::unique_ptr<StepData> continuous_data = continuous.make_data();
  const std::vector<Apex> mapped = iterate(continuous, *continuous_data, start, alpha, 4);
  ASSERT_EQ(mapped.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(mapped[i].y, run.hops[i].step.apex.y, 1e-9) << i;
    EXPECT_NEAR(mapped[i].vx, run.hops[i].step.apex.vx, 1e-9) << i;
  }
  // Where the swing reaches its touchdown posture before each touchdown (the Fig. 2 gait's long
  // flight), the reset map, which starts every hop in that posture at rest, agrees hop by hop.
  const double arrives = reset_gap(params, start, alpha, 4);
  EXPECT_LT(arrives, 1e-4);
  // Slow hip motors (3 rad/s) cannot swing the leg forward in time: the leg touches down short
  // of its posture and the two maps part.
  params.actuators.hip.speed = 3;
  const double short_of_it = reset_gap(params, start, alpha, 2);
  EXPECT_GT(short_of_it, 1e-3);
  EXPECT_GT(short_of_it, 20 * arrives);
  std::printf("continuous vs reset map, per hop: %.2g m (swing arrives), %.2g m (slow hip)\n",
              arrives, short_of_it);
}

}  // namespace
}  // namespace hoplab
