// The ODE leg's contact on a slope is the slope's: its normal is perpendicular to the segment and
// its friction lies along it. The leg is held rigid (stiff joint servos; the main body's pitch is
// fixed), so it is one block with a point contact on an inclined plane: with mu > tan(angle) it
// stays, with mu < tan(angle) it slides down with the textbook acceleration g (sin - mu cos).
#include <gtest/gtest.h>

#include <cmath>

#include "hoplab/core/shaped_terrain.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/sim/leg_world.hpp"
#include "hoplab/sim/terrain_contact.hpp"

namespace hoplab {
namespace {

constexpr double kG = 9.81, kRadius = 1e-3, kDt = 1e-5;

// The CoG's velocity after `time` of a rigid leg set down at rest on the slope of `angle` with
// friction mu.
Vec2 slide(double angle, double mu, double time) {
  const LegParams leg;
  // The slope through the origin, 4 m long.
  const PolylineTerrain slope = slope_terrain({angle, -2.0, 4.0, -2.0 * std::tan(angle)});
  const TerrainContact ground(slope, kRadius);
  Posture posture = posture_at_cog(leg, 0.0, 0.27, Vec2(0, 0.27));
  LegWorld world(leg, kG);
  world.set_state(posture.q, Vec4::Zero());
  // Set the foot on the surface: shifted along the normal by its clearance.
  const FootContact at = ground.nearest(world.foot_position(), 0.1);
  posture.q.head<2>() -= at.clearance * at.normal;
  world.set_state(posture.q, Vec4::Zero());
  const Vec2 held = posture.q.tail<2>();
  const int steps = static_cast<int>(std::lround(time / kDt));
  for (int i = 0; i < steps; ++i) {
    const LegState s = world.state();
    const Vec2 tau = -4000.0 * (s.q.tail<2>() - held) - 40.0 * s.qd.tail<2>();
    std::vector<GroundContact> touching;
    for (const FootContact& c : ground.contacts(world.foot_position(), 1e-5))
      touching.push_back({c.normal, -c.clearance, mu});
    world.step(kDt, tau, touching);
  }
  return world.cog_velocity();
}

TEST(SlopeContact, ALegOnASlopeSlidesAtGTimesSinMinusMuCos) {
  const double angle = 0.3, time = 0.1;
  const Vec2 down(-std::cos(angle), -std::sin(angle));  // downhill along the slope
  for (double mu : {0.0, 0.15}) {
    const Vec2 v = slide(angle, mu, time);
    const double expected = kG * (std::sin(angle) - mu * std::cos(angle)) * time;
    EXPECT_NEAR(v.dot(down), expected, 0.01 * expected) << "mu = " << mu;
    // It moves along the slope, neither into it nor off it.
    EXPECT_LT(std::abs(v.dot(Vec2(-down.y(), down.x()))), 0.01 * expected) << "mu = " << mu;
  }
}

TEST(SlopeContact, ALegOnASlopeWithMuAboveTheTangentStays) {
  const double angle = 0.3;  // tan = 0.309
  const Vec2 v = slide(angle, 0.4, 0.1);
  EXPECT_LT(v.norm(), 1e-3);
}

}  // namespace
}  // namespace hoplab
