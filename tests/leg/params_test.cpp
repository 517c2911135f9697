#include "hoplab/leg/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

TEST(LegParams, DefaultIsValidAndWeighs54Kg) {
  const LegParams p;
  EXPECT_NO_THROW(validate(p));
  EXPECT_NEAR(p.total_mass(), 5.4, 1e-12);
  EXPECT_EQ(p.thigh.length, 0.2);
  EXPECT_EQ(p.shank.length, 0.2);
  EXPECT_GT(p.body_mass, 0.5 * p.total_mass());  // most mass in the main body
}

void expect_rejected(const std::function<void(LegParams&)>& change, const std::string& message) {
  LegParams p;
  change(p);
  try {
    validate(p);
    FAIL() << "accepted: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
  }
}

TEST(LegParams, BadFieldsNameTheParameter) {
  expect_rejected([](LegParams& p) { p.body_mass = -1; }, "body_mass must be > 0");
  expect_rejected([](LegParams& p) { p.thigh.mass = 0; }, "thigh.mass must be > 0");
  expect_rejected([](LegParams& p) { p.shank.mass = NAN; }, "shank.mass must be finite and > 0");
  expect_rejected([](LegParams& p) { p.thigh.length = INFINITY; },
                  "thigh.length must be finite and > 0");
  expect_rejected([](LegParams& p) { p.shank.length = 0; }, "shank.length must be > 0");
  expect_rejected([](LegParams& p) { p.thigh.com = 0.25; },
                  "thigh.com must be within [0, thigh.length = 0.2], got 0.25");
  expect_rejected([](LegParams& p) { p.shank.com = -0.01; }, "shank.com must be within");
  expect_rejected([](LegParams& p) { p.shank.com = NAN; }, "shank.com must be finite");
  expect_rejected([](LegParams& p) { p.thigh.inertia = -1e-3; }, "thigh.inertia must be >= 0");
  expect_rejected(
      [](LegParams& p) {
        p.shank.com = 0;
        p.shank.inertia = 0;
      },
      "shank.inertia must be > 0 when shank.com is 0");
  expect_rejected([](LegParams& p) { p.knee = static_cast<Knee>(7); }, "knee must be");
}

TEST(LegParams, KneeNames) {
  EXPECT_EQ(knee_from_name("forward"), Knee::forward);
  EXPECT_EQ(knee_from_name("backward"), Knee::backward);
  EXPECT_STREQ(knee_name(Knee::backward), "backward");
  EXPECT_THROW(knee_from_name("sideways"), InputError);
}

TEST(LegParams, ZeroInertiaWithOffsetCoMIsValid) {
  LegParams p;
  p.thigh.inertia = 0;
  p.shank.inertia = 0;
  EXPECT_NO_THROW(validate(p));
}

}  // namespace
}  // namespace hoplab
