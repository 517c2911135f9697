// The generic analysis (slip/analysis.hpp) applied to SLIPic through the step interface.
#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"
#include "light_leg.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;
const FlatTerrain ground(0);
const Apex fig2{0, 0.5, 2.5};

double apex_energy(const StepModel& model, const Apex& a) {
  return model.mass() * (model.gravity() * a.y + 0.5 * a.vx * a.vx);
}

// Plain central difference of the apex map, against map_slope's Richardson extrapolation.
double central_difference(const StepModel& model, StepData& data, double y, double E,
                          const StepCommand& command, double h) {
  ApexMapResult up = apex_map(model, data, y + h, E, command, ground);
  ApexMapResult down = apex_map(model, data, y - h, E, command, ground);
  EXPECT_TRUE(up.ok && down.ok);
  return (up.y - down.y) / (2 * h);
}

class KneeDirection : public ::testing::TestWithParam<Knee> {};

TEST_P(KneeDirection, PeriodicAlphaIsAFixedPointOfTheApexMap) {
  SlipicParams p;
  p.leg.knee = GetParam();
  HybridModel model = slipic_model(p);
  const std::unique_ptr<StepData> data = model.make_data();
  const double E = apex_energy(model, fig2);
  auto periodic = periodic_alpha(model, *data, fig2, 5 * deg, 40 * deg, ground);
  ASSERT_FALSE(periodic.empty());
  for (const PeriodicSolution& s : periodic) {
    StepCommand command{s.value, {}, 0};
    StepResult r = model.step(*data, fig2, command, ground);
    ASSERT_TRUE(r.ok) << r.detail;
    EXPECT_NEAR(r.apex.y, fig2.y, 1e-9);
    EXPECT_NEAR(r.apex.vx, fig2.vx, 1e-9);

    auto fps = fixed_points(model, *data, command, E, 0.32, 0.8, 60, ground);
    const FixedPoint* at_fig2 = nullptr;
    for (const FixedPoint& fp : fps)
      if (std::abs(fp.y - fig2.y) < 1e-8) at_fig2 = &fp;
    ASSERT_NE(at_fig2, nullptr) << "no fixed point at y = 0.5 for alpha " << s.value;
    EXPECT_NEAR(at_fig2->vx, fig2.vx, 1e-7);
    EXPECT_NEAR(at_fig2->slope, s.slope, 1e-6);
    EXPECT_EQ(at_fig2->stable, std::abs(at_fig2->slope) < 1);
    for (const FixedPoint& fp : fps) {
      ApexMapResult next = apex_map(model, *data, fp.y, E, command, ground);
      ASSERT_TRUE(next.ok);
      EXPECT_NEAR(next.y, fp.y, 1e-9);
      EXPECT_NEAR(fp.slope, central_difference(model, *data, fp.y, E, command, 1e-4), 1e-6);
      EXPECT_NEAR(fp.slope, map_slope(model, *data, fp.y, E, command, ground), 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Slipic, KneeDirection, ::testing::Values(Knee::forward, Knee::backward));

TEST(SlipicAnalysis, MasslessSegmentsGiveSlipsPeriodicAlpha) {
  SlipicParams p;
  p.leg = test::light_leg(1e-9);
  HybridModel slipic = slipic_model(p);
  const std::unique_ptr<StepData> slipic_data = slipic.make_data();
  HybridModel slip = slip_model(equivalent_slip(p));
  const std::unique_ptr<StepData> slip_data = slip.make_data();
  auto a = periodic_alpha(slipic, *slipic_data, fig2, 5 * deg, 40 * deg, ground);
  auto b = periodic_alpha(slip, *slip_data, fig2, 5 * deg, 40 * deg, ground);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].value, b[i].value, 1e-4);
    EXPECT_NEAR(a[i].slope, b[i].slope, 1e-2);
  }
}

}  // namespace
}  // namespace hoplab
