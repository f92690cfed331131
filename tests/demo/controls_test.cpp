// The demo's keys change the scene by the documented steps, stop at the parameters' limits and cycle names.
#include <gtest/gtest.h>

#include "controls.hpp"

namespace morgana::demo {
namespace {

TEST(DemoControls, SunElevationStepsAndLimits) {
  scene::Scene s;
  s.sun.elevation_deg = 0.25;
  apply({Key::sun_up}, s);
  EXPECT_NEAR(s.sun.elevation_deg, 0.35, 1e-12);
  apply({Key::sun_down, true}, s);
  EXPECT_NEAR(s.sun.elevation_deg, -0.65, 1e-12);
  s.sun.elevation_deg = 89.5;
  EXPECT_NE(apply({Key::sun_up, true}, s).find("(maximum)"), std::string::npos);
  EXPECT_EQ(s.sun.elevation_deg, 90.0);
  s.sun.elevation_deg = -17.95;
  EXPECT_NE(apply({Key::sun_down}, s).find("(minimum)"), std::string::npos);
  EXPECT_EQ(s.sun.elevation_deg, -18.0);
}

TEST(DemoControls, SunKeysReplaceDateAndPlace) {
  scene::Scene s = scene::parse_scene(R"({"sun": {"date_utc": "2026-06-21T19:45:00Z"}})", "test");
  s.sun.elevation_deg = 1.0;
  EXPECT_NE(apply({Key::sun_up}, s).find("replaced"), std::string::npos);
  EXPECT_FALSE(s.sun.date_utc.has_value());
  EXPECT_NEAR(s.sun.elevation_deg, 1.1, 1e-12);
}

TEST(DemoControls, ShiftLowersTurbidityWindAndExposure) {
  scene::Scene s;
  s.sky.turbidity = 3.0;
  s.ocean.wind_speed_mps = 7.0;
  s.tonemap.ev = 0.0;
  apply({Key::turbidity}, s);
  apply({Key::wind, true}, s);
  apply({Key::exposure, true}, s);
  EXPECT_DOUBLE_EQ(s.sky.turbidity, 3.5);
  EXPECT_DOUBLE_EQ(s.ocean.wind_speed_mps, 6.0);
  EXPECT_DOUBLE_EQ(s.tonemap.ev, -0.5);
  s.sky.turbidity = 1.2;
  apply({Key::turbidity, true}, s);
  EXPECT_DOUBLE_EQ(s.sky.turbidity, 1.0);  // the Hosek-Wilkie tables start at 1
  s.ocean.wind_speed_mps = 40.0;
  apply({Key::wind}, s);
  EXPECT_DOUBLE_EQ(s.ocean.wind_speed_mps, 40.0);
}

TEST(DemoControls, ProfileAndToneMapperCycle) {
  scene::Scene s;
  s.atmosphere.profile = "standard";
  const char* profiles[] = {"thesis-inferior", "mock-mirage", "duct", "standard"};
  for (const char* expected : profiles) {
    apply({Key::profile}, s);
    EXPECT_EQ(s.atmosphere.profile, expected);
  }
  s.atmosphere.profile = "my_profile.json";  // outside the cycle: back to the first
  apply({Key::profile}, s);
  EXPECT_EQ(s.atmosphere.profile, "standard");
  s.tonemap.op = "uncharted2";
  const char* ops[] = {"reinhard", "reinhard_white", "linear", "hue_preserving", "pbr_neutral", "uncharted2"};
  for (const char* expected : ops) {
    apply({Key::tonemapper}, s);
    EXPECT_EQ(s.tonemap.op, expected);
  }
}

TEST(DemoControls, AutoExposureTogglesAndOtherKeysLeaveTheScene) {
  scene::Scene s;
  s.tonemap.auto_exposure = true;
  apply({Key::auto_exposure}, s);
  EXPECT_FALSE(s.tonemap.auto_exposure);
  apply({Key::auto_exposure}, s);
  EXPECT_TRUE(s.tonemap.auto_exposure);
  const scene::Scene before = s;
  EXPECT_TRUE(apply({Key::screenshot}, s).empty());
  EXPECT_TRUE(apply({Key::panel}, s).empty());  // the demo shows or hides its panel
  EXPECT_TRUE(apply({Key::quit}, s).empty());
  EXPECT_EQ(s.sun.elevation_deg, before.sun.elevation_deg);
  EXPECT_EQ(s.tonemap.op, before.tonemap.op);
}

}  // namespace
}  // namespace morgana::demo
