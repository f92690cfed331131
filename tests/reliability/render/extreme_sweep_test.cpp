// The extreme-case sweep: ≥1000 combinations of turbidity, albedo, sun −18..90°, wind 0..40 m/s, every
// profile, observer 0..2000 m and time up to 1e7 s, rendered small on lavapipe in linear HDR: no NaN/Inf pixel and
// no validation message. Profile and observer height change in the outer loops, so tables rebuild rarely. An eye
// among the crests (below half the significant wave height) is refused by set_scene with an error naming the wave
// height, and counted (0.5 m from 7 m/s on, 5 m in the gale).
#include <gtest/gtest.h>

#include <cmath>

#include "gpu_test.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace {

class ExtremeSweep : public morgana::test::GpuTest {};

TEST_F(ExtremeSweep, NoNonFinitePixelAndNoValidationMessage) {
  const char* profiles[] = {"standard", "thesis-inferior", "mock-mirage", "duct"};
  const double observers[] = {0.5, 5.0, 100.0, 2000.0};  // the scene's lowest eye height is 0.5 m
  const double turbidities[] = {1.0, 2.5, 6.0, 10.0};
  const double albedos[] = {0.0, 0.3, 1.0};
  const double suns[] = {-18.0, -4.0, -0.6, 0.0, 0.3, 5.0, 45.0, 90.0};
  const double winds[] = {0.0, 7.0, 40.0};
  const double times[] = {0.0, 1e7};
  morgana::scene::Renderer renderer(ctx);
  int cases = 0, bad_pixels = 0, refused = 0;
  for (const char* profile : profiles)
    for (double observer : observers)
      for (size_t i = 0; i < 4 * 3 * 8 * 3 * 2; i += 9) {  // a stride through the inner product: 64 per table
        morgana::scene::Scene s = morgana::scene::builtin_scene("default");
        s.width = 32;
        s.height = 18;
        s.atmosphere.profile = profile;
        s.camera.height_m = observer;
        s.sky.turbidity = turbidities[i % 4];
        s.sky.albedo = albedos[(i / 4) % 3];
        s.sun.elevation_deg = suns[(i / 12) % 8];
        s.ocean.wind_speed_mps = winds[(i / 96) % 3];
        s.time_s = times[(i / 288 + i) % 2];
        s.camera.pitch_deg = (i % 5) - 2.0;
        ++cases;
        try {
          renderer.set_scene(s);
        } catch (const morgana::InputError& e) {
          EXPECT_NE(std::string(e.what()).find("significant wave height"), std::string::npos) << e.what();
          EXPECT_LT(observer, 100.0) << e.what();
          ++refused;
          continue;
        }
        const auto frame = morgana::scene::render_offline(ctx, renderer, /*hdr=*/true);
        for (float v : frame.rgba) bad_pixels += !std::isfinite(v);
      }
  EXPECT_EQ(bad_pixels, 0);
  EXPECT_GE(cases, 1000);
  EXPECT_GT(refused, 0);
  RecordProperty("cases", cases);
  RecordProperty("refused", refused);
}

}  // namespace
