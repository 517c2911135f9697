#include "hoplab/slip/slip_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "support/reference_slip.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

struct Case {
  const char* name;
  double m, k, l0, y, vx, alpha;
};

// Robot scale (Fig. 2 apex and neighbours) and the human scale of the issue.
const Case cases[] = {
    {"robot_fig2", 5.4, 4000, 0.30, 0.50, 2.5, 24.3 * deg},
    {"robot_low_fast", 5.4, 4000, 0.30, 0.35, 3.5, 28 * deg},
    {"robot_high_slow", 5.4, 8000, 0.30, 0.60, 1.2, 15 * deg},
    {"robot_steep", 5.4, 2000, 0.30, 0.45, 2.0, 30 * deg},
    {"human", 80, 20000, 1.0, 1.0, 5.0, 22 * deg},
    {"human_fast", 80, 20000, 1.0, 1.1, 7.0, 30 * deg},
};

double apex_energy(double m, double g, const Apex& a) {
  return m * (g * a.y + 0.5 * a.vx * a.vx);
}

class AgainstReference : public ::testing::TestWithParam<std::tuple<Case, StanceIntegratorKind>> {};

TEST_P(AgainstReference, ApexEventsAndEnergy) {
  auto [c, integrator] = GetParam();
  SlipParams params;
  params.m = c.m;
  params.spring.k = c.k;
  params.l0 = c.l0;
  params.stance.integrator = integrator;
  HybridModel model = slip_model(params);
  const std::unique_ptr<StepData> data = model.make_data();
  StepResult r = model.step(*data, {0, c.y, c.vx}, {c.alpha, {}, 0}, FlatTerrain(0));
  reference::Step ref = reference::step(reference::linear_leg(c.m, c.k, c.l0), c.y, c.vx, c.alpha);
  ASSERT_TRUE(ref.ok) << c.name;
  ASSERT_TRUE(r.ok) << c.name << ": " << r.detail;
  EXPECT_NEAR(r.apex.y, ref.y, 1e-9) << c.name;
  EXPECT_NEAR(r.apex.vx, ref.vx, 1e-9) << c.name;
  EXPECT_NEAR(r.apex.x, ref.x, 1e-9) << c.name;
  EXPECT_NEAR(r.touchdown.t, ref.t_touchdown, 1e-12) << c.name;
  EXPECT_NEAR(r.liftoff.t, ref.t_liftoff, 1e-12) << c.name;
  double E0 = apex_energy(c.m, 9.81, {0, c.y, c.vx});
  EXPECT_LT(std::abs(apex_energy(c.m, 9.81, r.apex) - E0) / E0, 1e-9) << c.name;
  // Lift-off at rest length, with the foot where it touched down.
  EXPECT_NEAR(std::hypot(r.liftoff.x - r.liftoff.foot_x, r.liftoff.y - r.liftoff.foot_y), c.l0,
              1e-12);
  EXPECT_EQ(r.liftoff.foot_x, r.touchdown.foot_x);
}

INSTANTIATE_TEST_SUITE_P(Slip, AgainstReference,
                         ::testing::Combine(::testing::ValuesIn(cases),
                                            ::testing::Values(StanceIntegratorKind::odeint,
                                                              StanceIntegratorKind::cvode)));

TEST(SlipModel, OdeintAndCvodeAgree) {
  SlipParams p;
  HybridModel fast = slip_model(p);
  const std::unique_ptr<StepData> fast_data = fast.make_data();
  p.stance.integrator = StanceIntegratorKind::cvode;
  HybridModel reference = slip_model(p);
  const std::unique_ptr<StepData> reference_data = reference.make_data();
  int checked = 0;
  for (double alpha : {18 * deg, 22 * deg, 26 * deg})
    for (double y : {0.4, 0.5, 0.6}) {
      StepResult a = fast.step(*fast_data, {0, y, 2.5}, {alpha, {}, 0}, FlatTerrain(0));
      StepResult b = reference.step(*reference_data, {0, y, 2.5}, {alpha, {}, 0}, FlatTerrain(0));
      ASSERT_EQ(a.ok, b.ok);
      if (!a.ok) continue;
      ++checked;
      EXPECT_NEAR(a.apex.y, b.apex.y, 1e-9);
      EXPECT_NEAR(a.apex.vx, b.apex.vx, 1e-9);
      EXPECT_NEAR(a.liftoff.t, b.liftoff.t, 1e-12);
    }
  EXPECT_GE(checked, 7);
}

TEST(SlipModel, RectifiedSpringMatchesEq14AndConservesEnergy) {
  SlipParams p;
  p.spring.kind = SpringKind::rectified;
  p.spring.s_seg = 0.2;
  p.spring.c_rot = 70.0;  // stiffness at rest ~4000 N/m
  for (auto integrator : {StanceIntegratorKind::odeint, StanceIntegratorKind::cvode}) {
    p.stance.integrator = integrator;
    HybridModel model = slip_model(p);
    const std::unique_ptr<StepData> data = model.make_data();
    for (double alpha : {22 * deg, 26 * deg}) {
      StepResult r = model.step(*data, {0, 0.5, 2.5}, {alpha, {}, 0}, FlatTerrain(0));
      auto ref = reference::step(reference::rectified_leg(5.4, 70.0, 0.2, 0.3), 0.5, 2.5, alpha);
      ASSERT_TRUE(ref.ok && r.ok) << r.detail;
      EXPECT_NEAR(r.apex.y, ref.y, 1e-9);
      EXPECT_NEAR(r.liftoff.t, ref.t_liftoff, 1e-12);
      double E0 = apex_energy(5.4, 9.81, {0, 0.5, 2.5});
      EXPECT_LT(std::abs(apex_energy(5.4, 9.81, r.apex) - E0) / E0, 1e-9);
    }
  }
}

TEST(LegSpring, RectifiedEnergyIsTheIntegralOfTheForce) {
  LegSpring s = LegSpring::rectified(40.0, 0.2, 0.3);
  for (double l : {0.15, 0.22, 0.29}) {
    double h = 1e-6, dE = (s.energy(l + h) - s.energy(l - h)) / (2 * h);
    EXPECT_NEAR(-dE, s.force(l), 1e-6 * std::abs(s.force(l)) + 1e-9);
  }
  // Stiffness at rest against a finite difference of the force.
  double h = 1e-6, k = -(s.force(0.3 + h) - s.force(0.3 - h)) / (2 * h);
  EXPECT_NEAR(s.stiffness_at_rest(), k, 1e-5 * k);
  // A rectified model built from k alone has that stiffness at rest.
  SlipParams p;
  p.spring.kind = SpringKind::rectified;
  EXPECT_NEAR(slip_model(p).stiffness(), 4000, 1e-9);
  EXPECT_NEAR(stance_spring(p.spring, p.l0, 4000).stiffness_at_rest(), 4000, 1e-9);
}

// Vertical hopping (alpha = 0, vx = 0) is one-dimensional: y'' = k/m (l0 - y) - g in stance, a
// harmonic oscillation about y_eq = l0 - m g / k. Stance lasts (2 pi - 2 theta) / w with
// theta = atan2(v / w, m g / k) and the apex returns to the start height.
TEST(SlipModel, VerticalHoppingClosedForm) {
  for (auto integrator : {StanceIntegratorKind::odeint, StanceIntegratorKind::cvode}) {
    SlipParams p;
    p.stance.integrator = integrator;
    HybridModel model = slip_model(p);
    const std::unique_ptr<StepData> data = model.make_data();
    double y0 = 0.45, g = 9.81, w = std::sqrt(4000 / 5.4);
    StepResult r = model.step(*data, {0, y0, 0}, {0, {}, 0}, FlatTerrain(0));
    ASSERT_TRUE(r.ok) << r.detail;
    double t_fall = std::sqrt(2 * (y0 - 0.3) / g), v = g * t_fall;
    double theta = std::atan2(v / w, 5.4 * g / 4000);
    EXPECT_NEAR(r.touchdown.t, t_fall, 1e-15);
    EXPECT_NEAR(r.stance_time, (2 * M_PI - 2 * theta) / w, 1e-12);
    EXPECT_NEAR(r.apex.y, y0, 1e-9);
    EXPECT_EQ(r.apex.vx, 0.0);
    EXPECT_NEAR(r.flight_time, 2 * t_fall, 1e-12);
  }
}

// A very stiff leg placed vertically reflects the CoG: the apex map tends to the identity, with
// deviations of the order of the stance time pi sqrt(m / k), so 10x smaller at 100x the k.
TEST(SlipModel, StiffSpringLimitIsAReflection) {
  auto deviation = [](double k) {
    SlipParams p;
    p.spring.k = k;
    HybridModel model = slip_model(p);
    const std::unique_ptr<StepData> data = model.make_data();
    StepResult r = model.step(*data, {0, 0.5, 2.0}, {0, {}, 0}, FlatTerrain(0));
    EXPECT_TRUE(r.ok) << r.detail;
    EXPECT_LT(r.stance_time, 1.5 * M_PI * std::sqrt(5.4 / k));
    return std::max(std::abs(r.apex.y - 0.5), std::abs(r.apex.vx - 2.0));
  };
  double coarse = deviation(1e8), fine = deviation(1e10);
  EXPECT_LT(coarse, 2e-2);
  EXPECT_LT(fine, 2e-3);
  EXPECT_NEAR(coarse / fine, 10, 2);
}

TEST(SlipModel, Failures) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  FlatTerrain ground(0);
  auto failure = [&](double y, double vx, double alpha, const HybridModel& m) {
    return m.step(*m.make_data(), {0, y, vx}, {alpha, {}, 0}, ground).failure;
  };
  EXPECT_EQ(failure(0.25, 2, 10 * deg, model), Failure::apex_below_touchdown);
  EXPECT_EQ(failure(0.5, 0.3, 60 * deg, model), Failure::reversal);
  EXPECT_EQ(failure(0.35, 5, -40 * deg, model), Failure::no_apex);
  SlipParams soft;
  soft.spring.k = 100;
  HybridModel soft_model = slip_model(soft);
  EXPECT_EQ(failure(0.5, 1, 10 * deg, soft_model), Failure::fall);
  EXPECT_EQ(model.step(*data, {0, 0.5, 2}, {0.2, {}, 0}, FlatTerrain(-1e6)).failure,
            Failure::no_touchdown);
  StepResult r = model.step(*data, {0, 0.5, 0.3}, {60 * deg, {}, 0}, ground);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.detail.empty());
  EXPECT_STREQ(failure_name(r.failure), "reversal");
}

TEST(SlipModel, CommandStiffnessOverridesTheModel) {
  SlipParams p;
  p.spring.k = 6000;
  HybridModel stiff = slip_model(p);
  const std::unique_ptr<StepData> stiff_data = stiff.make_data();
  HybridModel base = slip_model();
  const std::unique_ptr<StepData> base_data = base.make_data();
  StepResult a = base.step(*base_data, {0, 0.5, 2.5}, {24 * deg, 6000.0, 0}, FlatTerrain(0));
  StepResult b = stiff.step(*stiff_data, {0, 0.5, 2.5}, {24 * deg, {}, 0}, FlatTerrain(0));
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.apex.y, b.apex.y);
}

TEST(SlipModel, AnApexBeyondAMillionMetresIsRefused) {
  // Issue 13: at x = 1e12 the rounding of x (1e-4 m) changed the apex (0.49883 against
  // 0.49903). Up to 1e6 m the step is that of x = 0 to the accuracy of the tests.
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  const StepCommand command{24.3 * deg, {}, 0};
  const StepResult here = model.step(*data, {0, 0.5, 2.5}, command, FlatTerrain(0));
  const StepResult far = model.step(*data, {1e6, 0.5, 2.5}, command, FlatTerrain(0));
  ASSERT_TRUE(here.ok && far.ok);
  EXPECT_NEAR(far.apex.y, here.apex.y, 1e-9);
  EXPECT_NEAR(far.apex.x - 1e6, here.apex.x, 1e-9);
  for (double x : {1.0000001e6, -2e6, 1e12, 1e308}) {
    try {
      model.step(*data, {x, 0.5, 2.5}, command, FlatTerrain(0));
      ADD_FAILURE() << x;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("x must be within +-1e6 m", 0), 0u) << e.what();
    }
  }
}

TEST(SlipModel, BadInputNamesTheParameter) {
  HybridModel model = slip_model();
  const std::unique_ptr<StepData> data = model.make_data();
  FlatTerrain ground(0);
  auto message = [&](const Apex& a, const StepCommand& c) {
    try {
      model.step(*data, a, c, ground);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({0, 0.5, 2}, {2.0, {}, 0}), "alpha must be in (-pi/2, pi/2), got 2");
  EXPECT_NE(message({0, 0.5, 2}, {-M_PI / 2, {}, 0}).find("alpha"), std::string::npos);
  EXPECT_NE(message({0, NAN, 2}, {0.3, {}, 0}).find("y must be finite, got nan"),
            std::string::npos);
  EXPECT_NE(message({0, 0.5, INFINITY}, {0.3, {}, 0}).find("vx"), std::string::npos);
  EXPECT_NE(message({0, 0.5, -1}, {0.3, {}, 0}).find("vx"), std::string::npos);
  EXPECT_NE(message({INFINITY, 0.5, 1}, {0.3, {}, 0}).find("x must"), std::string::npos);
  EXPECT_NE(message({0, 0.5, 2}, {NAN, {}, 0}).find("alpha must be finite"), std::string::npos);
  EXPECT_NE(message({0, 0.5, 2}, {0.3, -5.0, 0}).find("k must be > 0"), std::string::npos);
  EXPECT_NE(message({0, 0.5, 2}, {0.3, {}, 1.0}).find("dE"), std::string::npos);
}

TEST(SlipParams, ValidationNamesTheParameter) {
  auto message = [](SlipParams p) {
    try {
      HybridModel model = slip_model(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SlipParams p;
  p.spring.k = -5;
  EXPECT_EQ(message(p), "k must be > 0, got -5");
  p = {};
  p.m = NAN;
  EXPECT_NE(message(p).find("m must"), std::string::npos);
  p = {};
  p.l0 = INFINITY;
  EXPECT_NE(message(p).find("l0"), std::string::npos);
  p = {};
  p.g = 0;
  EXPECT_NE(message(p).find("g must"), std::string::npos);
  p = {};
  p.spring.kind = SpringKind::rectified;
  p.spring.s_seg = 0.1;  // 2 s_seg < l0
  EXPECT_NE(message(p).find("s_seg must be > l0 / 2"), std::string::npos);
  p.spring.s_seg = 0.2;
  p.spring.c_rot = -1.0;
  EXPECT_NE(message(p).find("c_rot"), std::string::npos);
  p = {};
  p.stance.rtol = 0.0;
  EXPECT_NE(message(p).find("rtol"), std::string::npos);
  p.stance.rtol = 1e-300;  // accepted before, then every step diverged (issue 27)
  EXPECT_NE(message(p).find("rtol must be in (1e-15, 0.01), got 1e-300"), std::string::npos);
  EXPECT_EQ(message(SlipParams{}), "no error");
}

}  // namespace
}  // namespace hoplab
