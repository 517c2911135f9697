// The leg fit (fit/leg_fit.hpp): from a perturbed start it returns to the leg whose own
// read-outs are the targets; a target no leg in the bounds can reach is reported as not met
// with its residual; the coordinates keep the total mass and the physical bounds; bad input
// names the parameter. The targets are the Fig. 2 ones, which take milliseconds a leg.
#include "hoplab/fit/leg_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/presets.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;

const std::vector<std::string> kFig2 = {"fig2_alpha", "fig2_l0_plus", "touchdown_inner_knee",
                                        "touchdown_loss"};

// The catalogue's targets with the paper values replaced by the read-outs of `leg`, and the
// tolerances divided by `sharpen`: the leg is then an exact fit.
std::vector<LegTarget> targets_made_by(const LegParams& leg, double sharpen) {
  const std::vector<Readout> values = leg_readouts(leg, kFig2);
  std::vector<LegTarget> targets;
  for (std::size_t i = 0; i < kFig2.size(); ++i) {
    LegTarget t = paper_target(kFig2[i]);
    t.paper = values[i].value;
    t.tolerance /= sharpen;
    targets.push_back(t);
  }
  return targets;
}

LegFitSpec spec_from(const LegParams& start, std::vector<LegTarget> targets) {
  LegFitSpec spec;
  spec.start = start;
  spec.targets = std::move(targets);
  spec.free = {"thigh.mass", "shank.length"};
  spec.setup.knee = start.knee;
  spec.options.max_evaluations = 300;
  spec.options.x_tolerance = 1e-4;
  return spec;
}

TEST(LegFit, FromAPerturbedStartItReturnsToTheLegThatMadeTheTargets) {
  const LegParams truth = leg_preset("paper");
  LegParams start = with_leg_coordinate(truth, "thigh.mass", 1.5 * truth.thigh.mass);
  start = with_leg_coordinate(start, "shank.length", truth.shank.length - 0.02);
  const LegFitResult fit = fit_leg(spec_from(start, targets_made_by(truth, 100)));
  ASSERT_EQ(fit.parameters.size(), 2u);
  EXPECT_NEAR(fit.parameters[0].fitted, truth.thigh.mass, 2e-3);
  EXPECT_NEAR(fit.parameters[1].fitted, truth.shank.length, 2e-4);
  EXPECT_NEAR(fit.leg.total_mass(), truth.total_mass(), 1e-12);
  EXPECT_NEAR(fit.leg.body_mass, truth.total_mass() - fit.leg.thigh.mass - fit.leg.shank.mass,
              1e-12);
  EXPECT_GT(fit.fit.start_cost, 100);  // the start was far, in the sharpened tolerances
  for (const LegFitRow& row : fit.rows) {
    EXPECT_TRUE(row.met) << row.target.name << " residual " << row.residual;
    EXPECT_FALSE(row.start.value == row.fitted.value) << row.target.name;
  }
  EXPECT_LE(fit.fit.evaluations, 300);
}

TEST(LegFit, TheRowsAreTheFittedLegsReadoutsAndTheirResiduals) {
  const LegParams start = leg_preset("paper");
  LegFitSpec spec = spec_from(start, {paper_target("fig2_alpha"), paper_target("fig2_l0_plus")});
  spec.options.max_evaluations = 20;
  const LegFitResult fit = fit_leg(spec);
  const std::vector<Readout> again = leg_readouts(fit.leg, {"fig2_alpha", "fig2_l0_plus"});
  for (std::size_t i = 0; i < 2; ++i) {
    const LegFitRow& row = fit.rows[i];
    EXPECT_EQ(row.fitted.value, again[i].value);
    EXPECT_DOUBLE_EQ(row.residual, (row.fitted.value - row.target.paper) / row.target.tolerance);
    EXPECT_EQ(row.met, std::abs(row.residual) <= 1);
  }
  double cost = 0;
  for (const LegFitRow& row : fit.rows) cost += row.residual * row.residual;
  EXPECT_DOUBLE_EQ(fit.fit.cost, cost);
  EXPECT_EQ(fit.leg.thigh.length, start.thigh.length);  // not freed, kept
}

TEST(LegFit, ATargetNoLegInTheBoundsReachesIsReportedAsNotMet) {
  // The impact loss of the Fig. 2 touchdown cannot reach 60 % with the segment masses bounded
  // by 0.1 kg each: the fit ends at the bound with the residual it could not remove.
  LegTarget loss = paper_target("touchdown_loss");
  loss.paper = 0.6;
  LegTarget alpha = paper_target("fig2_alpha");
  alpha.paper = 17.8 * deg;
  LegFitSpec spec = spec_from(leg_preset("paper"), {loss, alpha});
  spec.free = {"thigh.mass", "shank.mass"};
  spec.start = with_leg_coordinate(spec.start, "thigh.mass", 0.08);
  spec.start = with_leg_coordinate(spec.start, "shank.mass", 0.08);
  spec.bounds = {{"thigh.mass", {0.05, 0.1}}, {"shank.mass", {0.05, 0.1}}};
  spec.options.max_evaluations = 60;
  const LegFitResult fit = fit_leg(spec);
  const LegFitRow& row = fit.rows[0];
  EXPECT_FALSE(row.met);
  EXPECT_LT(row.residual, -1);
  EXPECT_LT(row.fitted.value, 0.6 - 0.04);
  EXPECT_TRUE(fit.parameters[0].at_bound || fit.parameters[1].at_bound);
  const std::string table = leg_fit_table(fit);
  EXPECT_NE(table.find("touchdown_loss"), std::string::npos);
  EXPECT_NE(table.find("NOT MET"), std::string::npos) << table;
  EXPECT_NE(table.find("at a bound"), std::string::npos) << table;
}

TEST(LegFit, ACoordinateChangeKeepsTheTotalMassAndTheSegmentsShape) {
  const LegParams leg = leg_preset("fig2");
  const double ratio = leg_coordinate(leg, "thigh.inertia_ratio");
  LegParams longer = with_leg_coordinate(leg, "thigh.length", 0.25);
  EXPECT_DOUBLE_EQ(longer.thigh.com / longer.thigh.length, leg.thigh.com / leg.thigh.length);
  EXPECT_NEAR(leg_coordinate(longer, "thigh.inertia_ratio"), ratio, 1e-12);
  LegParams heavier = with_leg_coordinate(leg, "shank.mass", 1.0);
  EXPECT_NEAR(heavier.total_mass(), leg.total_mass(), 1e-12);
  EXPECT_NEAR(heavier.body_mass, leg.body_mass - 0.4, 1e-12);
  // The inertia ratio's cap: the mass split between the segment's two ends.
  LegParams cap = with_leg_coordinate(leg, "shank.inertia_ratio", 1.0);
  const Segment& s = cap.shank;
  const double m_near = s.mass * (s.length - s.com) / s.length, m_far = s.mass * s.com / s.length;
  EXPECT_NEAR(s.inertia, m_near * s.com * s.com + m_far * (s.length - s.com) * (s.length - s.com),
              1e-15);
}

std::string message_of(const LegFitSpec& spec) {
  try {
    fit_leg(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(LegFit, BadInputNamesTheParameter) {
  LegFitSpec spec = spec_from(leg_preset("paper"), {paper_target("fig2_alpha")});
  spec.options.max_evaluations = 1;
  LegFitSpec s = spec;
  s.targets.clear();
  EXPECT_EQ(message_of(s), "targets must be at least one target, got none");
  s = spec;
  s.targets[0].tolerance = 0;
  EXPECT_EQ(message_of(s), "fig2_alpha.tolerance must be > 0 and finite, got 0");
  s = spec;
  s.targets.push_back(s.targets[0]);
  EXPECT_EQ(message_of(s), "targets must be names without repeats, got fig2_alpha");
  s = spec;
  s.free = {"thigh.colour"};
  EXPECT_EQ(message_of(s).rfind("free must be names of leg coordinates (thigh.mass, ", 0), 0u);
  s = spec;
  s.bounds = {{"thigh.mass", {0.1, 5.5}}};
  EXPECT_EQ(message_of(s),
            "bounds.thigh.mass must be ordered and within (0, 5.4) kg (the total mass), got "
            "{0.1, 5.5}");
  s = spec;
  s.bounds = {{"shank.mass", {0.1, 1}}};
  EXPECT_EQ(message_of(s), "bounds must be bounds of free coordinates only, got shank.mass");
  s = spec;
  s.start = leg_preset("fig2");  // its thigh is 1.2 kg
  s.bounds = {{"thigh.mass", {1.5, 2}}};
  EXPECT_EQ(message_of(s), "thigh.mass must be within its bounds [1.5, 2] at the start, got 1.2");
}

}  // namespace
}  // namespace hoplab
