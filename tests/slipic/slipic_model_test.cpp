#include "hoplab/slipic/slipic_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "input_error.hpp"
#include "light_leg.hpp"
#include "support/step_once.hpp"

namespace hoplab {
namespace {

// Level ground at 0 that steps up by 5 cm at x_edge (an exact profile with one riser).
class EdgeAt final : public Terrain {
 public:
  explicit EdgeAt(double x_edge) : profile_{{x_edge, 0}, {x_edge, 0.05}} {}
  double height(double x) const override { return x < profile_[0].x ? 0 : 0.05; }
  const std::vector<TerrainVertex>* profile() const override { return &profile_; }

 private:
  std::vector<TerrainVertex> profile_;
};

constexpr double deg = M_PI / 180;
const FlatTerrain ground(0);

double apex_energy(const StepModel& model, const Apex& a) {
  return model.mass() * (model.gravity() * a.y + 0.5 * a.vx * a.vx);
}

SlipicParams with_knee(Knee knee, StanceIntegratorKind integrator = StanceIntegratorKind::odeint) {
  SlipicParams p;
  p.leg.knee = knee;
  p.stance.integrator = integrator;
  return p;
}

class KneeAndIntegrator : public ::testing::TestWithParam<std::tuple<Knee, StanceIntegratorKind>> {
 protected:
  HybridModel model = slipic_model(with_knee(std::get<0>(GetParam()), std::get<1>(GetParam())));
  const std::unique_ptr<StepData> data = model.make_data();
};

// The kinetic energy the leg's impact map (eq. 15) takes from the CoG at this touchdown.
double impact_loss(const StepModel& model, const SlipicParams& params, double alpha,
                   const StepResult& r) {
  const Vec2 v_minus(r.touchdown.vx, r.touchdown.vy);
  const Vec2 v_plus = cog_impact_map(params.leg, alpha, params.l0) * v_minus;
  return 0.5 * model.mass() * (v_minus.squaredNorm() - v_plus.squaredNorm());
}

TEST_P(KneeAndIntegrator, ApexEnergyIsConservedAndLiftOffIsAtTheStanceRestLength) {
  const SlipicParams params = with_knee(std::get<0>(GetParam()), std::get<1>(GetParam()));
  int checked = 0;
  for (double alpha : {12 * deg, 18 * deg, 24 * deg})
    for (Apex start : {Apex{0, 0.5, 2.5}, Apex{0, 0.4, 1.5}, Apex{0, 0.6, 3.0}}) {
      StepResult r = model.step(*data, start, {alpha, {}, 0}, ground);
      if (!r.ok) continue;  // a fall at a steep alpha from a low apex
      ++checked;
      // The apex energy comes back although the impact took some: the pre-compression (eq.
      // 16-17) put exactly the loss back into the spring.
      const double E0 = apex_energy(model, start);
      EXPECT_LT(std::abs(apex_energy(model, r.apex) - E0) / E0, 1e-9);
      EXPECT_GT(r.loss, 0);
      EXPECT_NEAR(r.loss, impact_loss(model, params, alpha, r), 1e-12 * r.loss);
      EXPECT_DOUBLE_EQ(r.l0_stance, model.touchdown_length() + r.dl);
      EXPECT_NEAR(std::hypot(r.liftoff.x - r.liftoff.foot_x, r.liftoff.y - r.liftoff.foot_y),
                  r.l0_stance, 1e-12);
    }
  EXPECT_GE(checked, 7);
}

TEST_P(KneeAndIntegrator, CommandedEnergyRaisesTheApexEnergyByExactlydE) {
  // 0.25 m segments reach far enough to store the Fig. 4 energy step of 11.5 J.
  SlipicParams long_leg = with_knee(std::get<0>(GetParam()), std::get<1>(GetParam()));
  long_leg.leg.thigh.length = long_leg.leg.shank.length = 0.25;
  HybridModel model = slipic_model(long_leg);
  const std::unique_ptr<StepData> data = model.make_data();
  const Apex start{0, 0.5, 2.5};
  const double E0 = apex_energy(model, start);
  for (double dE : {11.5, 2.0, -0.5}) {
    StepResult r = model.step(*data, start, {18 * deg, {}, dE}, ground);
    ASSERT_TRUE(r.ok) << r.detail;
    EXPECT_LT(std::abs(apex_energy(model, r.apex) - (E0 + dE)) / E0, 1e-9) << dE;
  }
}

TEST_P(KneeAndIntegrator, StanceStiffnessOfTheCommandSetsThePrecompression) {
  const Apex start{0, 0.5, 2.5};
  StepResult stiff = model.step(*data, start, {18 * deg, 6000.0, 0}, ground);
  StepResult own = model.step(*data, start, {18 * deg, {}, 0}, ground);
  ASSERT_TRUE(stiff.ok);
  ASSERT_TRUE(own.ok);
  // The commanded k shapes the stance (another apex speed) and the pre-compression still
  // returns the loss (the energy comes back): both used the same k.
  EXPECT_GT(std::abs(stiff.apex.vx - own.apex.vx), 1e-3);
  const double E0 = apex_energy(model, start);
  EXPECT_LT(std::abs(apex_energy(model, stiff.apex) - E0) / E0, 1e-9);
  EXPECT_LT(stiff.dl, own.dl);  // the same loss needs less compression of a stiffer spring
}

INSTANTIATE_TEST_SUITE_P(Slipic, KneeAndIntegrator,
                         ::testing::Combine(::testing::Values(Knee::forward, Knee::backward),
                                            ::testing::Values(StanceIntegratorKind::odeint,
                                                              StanceIntegratorKind::cvode)));

TEST(SlipicModel, RectifiedSpringConservesEnergyWithTheKneeRestFlexionTurned) {
  SlipicParams p;
  p.spring.kind = SpringKind::rectified;
  HybridModel model = slipic_model(p);
  const std::unique_ptr<StepData> data = model.make_data();
  const Apex start{0, 0.5, 2.5};
  const double E0 = apex_energy(model, start);
  for (double dE : {0.0, 2.0}) {
    TrajectoryResult run = run_trajectory(
        model, *data, start,
        [&](int, const Apex&) {
          return StepCommand{18 * deg, {}, dE};
        },
        1, ground, 1e-3);
    ASSERT_TRUE(run.ok) << run.detail;
    const StepResult& r = run.steps.front();
    EXPECT_LT(std::abs(apex_energy(model, r.apex) - (E0 + dE)) / E0, 1e-9);
    EXPECT_GT(r.l0_stance, p.l0);
    EXPECT_LT(r.l0_stance, 2 * p.spring.s_seg);
    EXPECT_NEAR(std::hypot(r.liftoff.x - r.liftoff.foot_x, r.liftoff.y - r.liftoff.foot_y),
                r.l0_stance, 1e-12);
    // From the impact on (stance rows), the total includes dE.
    const auto &E = run.trace.column("E_total"), &phase = run.trace.column("phase");
    for (std::size_t i = 0; i < E.size(); ++i) {
      if (phase[i] == 1) {
        EXPECT_LT(std::abs(E[i] - (E0 + dE)) / E0, 1e-9);
      }
    }
  }
}

TEST(SlipicModel, OdeintAndCvodeAgree) {
  HybridModel fast = slipic_model(with_knee(Knee::backward));
  const std::unique_ptr<StepData> fast_data = fast.make_data();
  HybridModel reference = slipic_model(with_knee(Knee::backward, StanceIntegratorKind::cvode));
  const std::unique_ptr<StepData> reference_data = reference.make_data();
  for (double alpha : {12 * deg, 16 * deg, 20 * deg}) {
    StepResult a = fast.step(*fast_data, {0, 0.5, 2.5}, {alpha, {}, 0}, ground);
    StepResult b = reference.step(*reference_data, {0, 0.5, 2.5}, {alpha, {}, 0}, ground);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_NEAR(a.apex.y, b.apex.y, 1e-9);
    EXPECT_NEAR(a.apex.vx, b.apex.vx, 1e-9);
    EXPECT_NEAR(a.liftoff.t, b.liftoff.t, 1e-12);
  }
}

// The trajectory rows at touchdown: the pre-impact flight row (v-) and the post-impact stance row
// (v+ = C(alpha, l0) v-, the lost kinetic energy now in E_spring), at the same time.
TEST(SlipicModel, TrajectoryKeepsTheTotalEnergyAcrossTheImpact) {
  for (Knee knee : {Knee::forward, Knee::backward}) {
    const SlipicParams params = with_knee(knee);
    HybridModel model = slipic_model(params);
    const std::unique_ptr<StepData> data = model.make_data();
    // The periodic alpha of the start apex keeps every hop at it.
    auto periodic = periodic_alpha(model, *data, {0, 0.5, 2.5}, 5 * deg, 40 * deg, ground);
    ASSERT_FALSE(periodic.empty());
    const double alpha = periodic.front().value;
    TrajectoryResult run = run_trajectory(
        model, *data, {0, 0.5, 2.5}, [&](int, const Apex&) { return alpha; }, 3, ground, 1e-3);
    ASSERT_TRUE(run.ok) << run.detail;
    const Trace& tr = run.trace;
    const auto &E = tr.column("E_total"), &t = tr.column("t"), &phase = tr.column("phase");
    const auto &vx = tr.column("vx"), &vy = tr.column("vy"), &E_spring = tr.column("E_spring");
    const double E0 = E.front();
    EXPECT_NEAR(E0, apex_energy(model, {0, 0.5, 2.5}), 1e-12 * E0);
    for (double e : E) EXPECT_LT(std::abs(e - E0) / E0, 1e-9);
    const Mat2 C = cog_impact_map(params.leg, alpha, params.l0);
    int impacts = 0;
    for (std::size_t i = 1; i < tr.row_count(); ++i) {
      if (!(phase[i - 1] == 0 && phase[i] == 1)) continue;
      ++impacts;
      ASSERT_EQ(t[i], t[i - 1]);
      const StepResult& step = run.steps[impacts - 1];
      const Vec2 v_minus(vx[i - 1], vy[i - 1]), v_plus(vx[i], vy[i]);
      EXPECT_EQ(v_minus, Vec2(step.touchdown.vx, step.touchdown.vy));
      EXPECT_LT((v_plus - C * v_minus).norm(), 1e-12);
      EXPECT_EQ(E_spring[i - 1], 0);
      EXPECT_NEAR(E_spring[i], step.loss, 1e-12 * step.loss);
      EXPECT_GT(v_plus.y(), v_minus.y());  // the impact slows the descent
    }
    EXPECT_EQ(impacts, 3);
  }
}

// Eq. 16-17: the loss scales with the segment masses, so dl (and the apex's offset from SLIP's)
// with their square root; without the pre-compression (dE = -loss) the offset is the velocity
// map's alone, linear in the masses.
TEST(SlipicModel, MasslessSegmentsConvergeToSlip) {
  const Apex start{0, 0.5, 2.5};
  double previous = NAN;
  for (double scale : {1e-3, 1e-5, 1e-7, 1e-9}) {
    SlipicParams p;
    p.leg = test::light_leg(scale);
    HybridModel slipic = slipic_model(p);
    const std::unique_ptr<StepData> slipic_data = slipic.make_data();
    HybridModel slip = slip_model(equivalent_slip(p));
    const std::unique_ptr<StepData> slip_data = slip.make_data();
    ASSERT_DOUBLE_EQ(slip.mass(), slipic.mass());
    double offset = 0, uncompensated = 0;
    for (double alpha : {18 * deg, 22 * deg, 26 * deg}) {
      StepResult a = slipic.step(*slipic_data, start, {alpha, {}, 0}, ground);
      StepResult b = slip.step(*slip_data, start, {alpha, {}, 0}, ground);
      StepResult c = slipic.step(*slipic_data, start, {alpha, {}, -a.loss}, ground);
      ASSERT_TRUE(a.ok && b.ok && c.ok);
      offset = std::max({offset, std::abs(a.apex.y - b.apex.y), std::abs(a.apex.vx - b.apex.vx),
                         std::abs(a.apex.x - b.apex.x)});
      uncompensated = std::max({uncompensated, std::abs(c.apex.y - b.apex.y),
                                std::abs(c.apex.vx - b.apex.vx), std::abs(c.apex.x - b.apex.x)});
    }
    if (!std::isnan(previous)) {
      EXPECT_NEAR(previous / offset, 10, 0.5) << scale;
    }
    EXPECT_LT(uncompensated, 10 * scale) << scale;
    previous = offset;
  }
  EXPECT_LT(previous, 3e-5);
}

using test::input_error_message;

bool names(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

TEST(SlipicModel, ATouchdownAtAStepEdgeIsAnEdgeContact) {
  // A 5 cm step up 1 cm before the level-ground foothold: the foot meets the riser's face.
  HybridModel model = slipic_model();
  const std::unique_ptr<StepData> data = model.make_data();
  StepCommand command;
  command.alpha = 18.5 * deg;
  const double x = model.step(*data, {0, 0.5, 2.5}, command, FlatTerrain(0)).touchdown.foot_x;
  const StepResult r = model.step(*data, {0, 0.5, 2.5}, command, EdgeAt(x - 0.01));
  EXPECT_EQ(r.failure, Failure::edge_contact) << r.detail;
  SlipicParams allow;
  allow.edge.allow_edge_contact = true;
  const StepResult allowed =
      test::step_once(slipic_model(allow), {0, 0.5, 2.5}, command, EdgeAt(x - 0.01));
  ASSERT_TRUE(allowed.ok) << allowed.detail;
  EXPECT_NEAR(allowed.touchdown.foot_x, x - 0.01, 1e-9);
  // 20 cm before the foothold the step is far behind the foot: it lands on the upper level.
  const StepResult upper = model.step(*data, {0, 0.5, 2.5}, command, EdgeAt(x - 0.2));
  ASSERT_TRUE(upper.ok) << upper.detail;
  EXPECT_NEAR(upper.touchdown.foot_y, 0.05, 1e-9);
}

TEST(SlipicModel, BadInputIsAnError) {
  HybridModel model = slipic_model();
  const std::unique_ptr<StepData> data = model.make_data();
  const Apex start{0, 0.5, 2.5};
  const double loss = model.step(*data, start, {18 * deg, {}, 0}, ground).loss;
  auto step = [&](Apex a, StepCommand c) {
    return input_error_message([&] { model.step(*data, a, c, ground); });
  };
  EXPECT_TRUE(names(step(start, {18 * deg, {}, -1.01 * loss}), "dE must be >= -loss"));
  EXPECT_TRUE(names(step(start, {M_PI / 2, {}, 0}), "alpha must be in (-pi/2"));
  EXPECT_TRUE(names(step(start, {-2.0, {}, 0}), "alpha"));
  EXPECT_TRUE(names(step(start, {NAN, {}, 0}), "alpha"));
  EXPECT_TRUE(names(step({0, NAN, 2.5}, {0.3, {}, 0}), "y"));
  EXPECT_TRUE(names(step({0, 0.5, NAN}, {0.3, {}, 0}), "vx"));
  EXPECT_TRUE(names(step(start, {0.3, {}, NAN}), "dE"));
  EXPECT_TRUE(names(step(start, {0.3, -1.0, 0}), "k must be > 0"));
  // A dE exactly cancelling the loss leaves the rest length at l0-: SLIP's stance.
  StepResult r = model.step(*data, start, {18 * deg, {}, -loss}, ground);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.dl, 0, 1e-9);

  SlipicParams p;
  p.spring.kind = SpringKind::rectified;
  p.spring.s_seg = 0.152;  // 0.32 rad of knee flexion at l0-: too little for the loss
  HybridModel rectified = slipic_model(p);
  const std::unique_ptr<StepData> rectified_data = rectified.make_data();
  EXPECT_TRUE(names(input_error_message([&] {
                      rectified.step(*rectified_data, start, {18 * deg, {}, 0}, ground);
                    }),
                    "l0+ must be < 2 s_seg"));
}

TEST(SlipicParams, Validation) {
  auto build = [](const std::function<void(SlipicParams&)>& change) {
    SlipicParams p;
    change(p);
    return input_error_message([&] { HybridModel model = slipic_model(p); });
  };
  EXPECT_TRUE(names(build([](SlipicParams& p) { p.spring.k = -5; }), "k must be > 0"));
  EXPECT_TRUE(names(build([](SlipicParams& p) { p.g = NAN; }), "g"));
  EXPECT_TRUE(names(build([](SlipicParams& p) { p.l0 = 0.5; }), "l0 must be within"));
  EXPECT_TRUE(names(build([](SlipicParams& p) { p.leg.thigh.mass = 0; }), "thigh.mass"));
  EXPECT_TRUE(names(
      build([](SlipicParams& p) { p.spring.kind = SpringKind::rectified, p.spring.s_seg = 0.1; }),
      "s_seg"));
  EXPECT_EQ(build([](SlipicParams&) {}), "no InputError");
}

TEST(SlipicModel, Parameters) {
  HybridModel model = slipic_model();
  const std::unique_ptr<StepData> data = model.make_data();
  nlohmann::json j = model.parameters();
  EXPECT_EQ(j["model"], "slipic");
  EXPECT_EQ(j["leg"]["knee"], "forward");
  EXPECT_DOUBLE_EQ(j["m"].get<double>(), LegParams{}.total_mass());
  EXPECT_EQ(model.name(), "slipic");
  EXPECT_EQ(model.trajectory_columns(), slip_model().trajectory_columns());
  const std::unique_ptr<StepData> other = model.make_data();
  StepResult a = model.step(*data, {0, 0.5, 2.5}, {0.3, {}, 0}, ground);
  StepResult b = model.step(*other, {0, 0.5, 2.5}, {0.3, {}, 0}, ground);
  EXPECT_EQ(a.apex.y, b.apex.y);
}

}  // namespace
}  // namespace hoplab
