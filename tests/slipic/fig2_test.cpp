// The Fig. 2 apex (y = 0.5 m, vx = 2.5 m/s; k = 4000 N/m, l0 = 0.30 m): periodic alpha of SLIP
// and of SLIPic for both knee directions, printed beside the paper's (figures.md). Our default
// leg is not the paper's, so the checks are sanity ranges: the impact slows the descent, so
// SLIPic needs a steeper leg than SLIP's 24.3 deg and runs higher in stance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/slip/slip_model.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double deg = M_PI / 180;
const FlatTerrain ground(0);
const Apex fig2{0, 0.5, 2.5};

struct Hop {
  double alpha = 0.0;
  StepResult step;
  double vy_after = 0.0;  // CoG vertical speed at the start of stance
  double y_min = 0.0, vx_min = 0.0;
};

Hop periodic_hop(const StepModel& model) {
  const std::unique_ptr<StepData> data = model.make_data();
  auto periodic = periodic_alpha(model, *data, fig2, 5 * deg, 40 * deg, ground);
  EXPECT_EQ(periodic.size(), 1u) << model.name();
  Hop hop;
  if (periodic.empty()) return hop;
  hop.alpha = periodic.front().value;
  TrajectoryResult run = run_trajectory(
      model, *data, fig2, [&](int, const Apex&) { return hop.alpha; }, 1, ground, 1e-4);
  EXPECT_TRUE(run.ok) << run.detail;
  hop.step = run.steps.front();
  const auto &y = run.trace.column("y"), &vx = run.trace.column("vx");
  const auto &vy = run.trace.column("vy"), &phase = run.trace.column("phase");
  hop.y_min = *std::min_element(y.begin(), y.end());
  hop.vx_min = *std::min_element(vx.begin(), vx.end());
  hop.vy_after = vy[std::find(phase.begin(), phase.end(), 1.0) - phase.begin()];
  return hop;
}

TEST(Fig2, PeriodicAlphaOfSlipAndSlipicForBothKnees) {
  HybridModel slip = slip_model(equivalent_slip(SlipicParams{}));
  const Hop s = periodic_hop(slip);
  EXPECT_NEAR(s.alpha / deg, 24.3, 0.3);  // figures.md: SLIP at 24.3 deg
  std::cout << "Fig. 2 apex 0.5 m, 2.5 m/s, k = 4000 N/m, l0 = 0.30 m (paper: SLIPic 17.8 deg, "
               "l_stance 0.336 m, vy -2.05 -> -1.9 m/s, y_min 0.24 m; SLIP 24.3 deg, 0.19 m)\n"
            << "  slip:            alpha " << s.alpha / deg << " deg, vy at touchdown "
            << s.step.touchdown.vy << " m/s, CoG min " << s.y_min << " m, vx min " << s.vx_min
            << " m/s\n";
  for (Knee knee : {Knee::forward, Knee::backward}) {
    SlipicParams p;
    p.leg.knee = knee;
    HybridModel model = slipic_model(p);
    const Hop h = periodic_hop(model);
    const StepResult& r = h.step;
    const double kinetic =
        0.5 * model.mass() * (r.touchdown.vx * r.touchdown.vx + r.touchdown.vy * r.touchdown.vy);
    const double fraction = r.loss / kinetic;
    std::cout << "  slipic " << knee_name(knee) << ": alpha " << h.alpha / deg << " deg, l0+ "
              << r.l0_stance << " m, loss " << r.loss << " J (" << 100 * fraction << " %), vy "
              << r.touchdown.vy << " -> " << h.vy_after << " m/s, CoG min " << h.y_min
              << " m, vx min " << h.vx_min << " m/s\n";
    ::testing::Test::RecordProperty(std::string("alpha_deg_") + knee_name(knee),
                                    std::to_string(h.alpha / deg));
    EXPECT_GT(h.alpha, 0);
    EXPECT_LT(h.alpha, s.alpha);
    EXPECT_GT(r.l0_stance, p.l0);
    EXPECT_LT(r.l0_stance, 0.4);
    EXPECT_GT(fraction, 0.01);
    EXPECT_LT(fraction, 0.5);
    if (knee == Knee::forward) {
      // The default leg is the forward-knee leg of Fig. 2: its read-outs (figures.md, about
      // +-2 % on a value, +-0.01 m on a position) within those reading tolerances or a bit more.
      EXPECT_NEAR(h.alpha / deg, 17.8, 1.0);
      EXPECT_NEAR(r.l0_stance, 0.336, 0.005);
      EXPECT_NEAR(h.vy_after, -1.9, 0.1);
      EXPECT_NEAR(h.y_min, 0.24, 0.01);
      EXPECT_NEAR(h.vx_min, 2.09, 0.05);
    }
    EXPECT_LT(r.touchdown.vy, 0);  // the impact slows the descent, not reverses it
    EXPECT_GT(h.vy_after, r.touchdown.vy);
    EXPECT_LT(h.vy_after, 0);
    EXPECT_GT(h.y_min, s.y_min);  // the longer stance spring holds the CoG higher
  }
}

}  // namespace
}  // namespace hoplab
