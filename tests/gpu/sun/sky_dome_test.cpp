// The sky pass on the dome against one bilinear texture sample per pixel (SkyShading::dome against SkyShading::per_pixel), over views
// from telephoto to 120 degrees, looking at the horizon, the zenith and the nadir.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "gpu_test.hpp"
#include "sun_scene.hpp"

namespace {

using namespace morgana;

struct View {
  double pitch_deg, yaw_from_sun_deg, fov_deg;
};

using SkyDome = test::GpuTest;

struct Case {
  double sun_elevation_deg;
  std::vector<View> views;
};

TEST_F(SkyDome, MatchesPerPixelSampling) {
  // A sun below the sea (the sky alone) and a high sun, whose circumsolar glow the dome's fine window serves.
  const Case cases[] = {
      {-2.0, {{0.0, 0.0, 20.0}, {2.0, 0.0, 0.5}, {-1.0, 30.0, 60.0}, {45.0, 170.0, 90.0}, {89.0, 0.0, 60.0},
              {-89.0, 90.0, 120.0}, {10.0, 180.0, 120.0}, {0.1, -60.0, 2.0}}},
      {35.0, {{35.0, 0.0, 20.0}, {40.0, 20.0, 60.0}, {60.0, -10.0, 40.0}, {20.0, 8.0, 10.0}}}};
  for (const Case& sun_case : cases) {
    test::SunScene scene{"standard", 10.0, sun_case.sun_elevation_deg, 250.0, 0.0, 20.0, 96};
    const auto table = test::scene_table(scene);
    sun::SunPass pass(ctx);
    pass.set_table(*table);
    sun::OfflineRenderer renderer(ctx, scene.size, scene.size);
    renderer.set_sky(sky::cook(scene.turbidity, 0.1, std::max(0.0, pass.sky_sun_elevation(glm::radians(scene.sun_elevation_deg)))));
    for (const View& view : sun_case.views) {
      Camera camera = test::scene_camera(pass, scene);
      camera.pitch = glm::radians(view.pitch_deg);
      camera.yaw = glm::radians(scene.sun_azimuth_deg + view.yaw_from_sun_deg);
      camera.fov_y = glm::radians(view.fov_deg);
      sun::SunFrame frame = test::scene_frame(camera, scene);
      frame.sky_shading = sun::SkyShading::dome;
      const sun::OfflineFrame dome = renderer.render(pass, frame);
      frame.sky_shading = sun::SkyShading::per_pixel;
      const sun::OfflineFrame pixel = renderer.render(pass, frame);
      // The disc (identical in both) is left out: around it the sky is compared.
      const sun::ScreenRect disc = sun::screen_rect(frame.camera, pass.apparent_extent(frame));
      const auto on_disc = [&](size_t p) {
        const double u = (p % scene.size + 0.5) / scene.size, v = (p / scene.size + 0.5) / scene.size;
        const double margin = 3.0 / scene.size;
        return !disc.empty() && u > disc.u0 - margin && u < disc.u1 + margin && v > disc.v0 - margin &&
               v < disc.v1 + margin;
      };
      double brightest = 0.0, worst_sky = 0.0, worst_sea = 0.0;
      size_t mask_differs = 0;
      for (size_t p = 0; p < pixel.rgba.size() / 4; ++p)
        for (int c = 0; c < 3; ++c)
          if (!on_disc(p)) brightest = std::max(brightest, double(pixel.rgba[p * 4 + c]));
      for (size_t p = 0; p < pixel.rgba.size() / 4; ++p) {
        for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(dome.rgba[p * 4 + c]));
        mask_differs += dome.rgba[p * 4 + 3] != pixel.rgba[p * 4 + 3];
        if (on_disc(p)) continue;
        double& worst = pixel.rgba[p * 4 + 3] > 0.0f ? worst_sky : worst_sea;
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(double(dome.rgba[p * 4 + c]) - pixel.rgba[p * 4 + c]) / brightest);
      }
      std::printf("sun %5.1f, view pitch %5.1f yaw %6.1f fov %5.1f: max |dome - per pixel| / brightest: sky %.2e, "
                  "sea %.2e; mask differs at %zu px\n", sun_case.sun_elevation_deg, view.pitch_deg,
                  view.yaw_from_sun_deg, view.fov_deg, worst_sky, worst_sea, mask_differs);
      // The sky: the same texels (every other one where the sky is smooth), interpolated over triangles instead of
      // bilinearly; fp16 steps are 5e-4 here.
      EXPECT_LE(worst_sky, 2e-3) << "pitch " << view.pitch_deg << " fov " << view.fov_deg;
      // Below the sea horizon (the ocean's, a defined colour only): the nadir's long facets bend the azimuth.
      EXPECT_LE(worst_sea, 5e-2) << "pitch " << view.pitch_deg << " fov " << view.fov_deg;
      EXPECT_LE(mask_differs, scene.size) << "at most one pixel per column, on the sea horizon";
    }
  }
}


// With a sea that covers everything below its horizon (the scene's ocean), the sky pass draws only the pixels at or
// above 2 pixels below the sea horizon: the same values there, nothing below. The frame drawn before (looking up:
// all sky) stays in the rows below, as lavapipe keeps an image's memory across the pass's UNDEFINED layout.
TEST_F(SkyDome, LeavesThePixelsBelowTheSeaHorizonToTheSea) {
  test::SunScene scene{"standard", 10.0, 1.0, 250.0, 0.0, 20.0, 96};
  sun::SunPass pass(ctx);
  pass.set_table(*test::scene_table(scene));
  sun::OfflineRenderer renderer(ctx, scene.size, scene.size);
  renderer.set_sky(sky::cook(scene.turbidity, 0.1, pass.sky_sun_elevation(glm::radians(scene.sun_elevation_deg))));
  Camera camera = test::scene_camera(pass, scene);
  for (const sun::SkyShading shading : {sun::SkyShading::dome, sun::SkyShading::per_pixel}) {
    const auto render = [&](double pitch_deg, bool sea_covers) {
      camera.pitch = glm::radians(pitch_deg);
      sun::SunFrame frame = test::scene_frame(camera, scene);
      frame.sky_shading = shading;
      frame.sea_covers_below_horizon = sea_covers;
      return std::make_pair(frame, renderer.render(pass, frame));
    };
    const sun::OfflineFrame whole = render(-3.0, false).second;
    const sun::OfflineFrame before = render(40.0, false).second;
    const auto [frame, covered] = render(-3.0, true);
    const sun::PixelRect rect = pass.sky_rect(frame, scene.size, scene.size);
    // Looking 3 degrees down through 20: the sea horizon (-0.1 degree) is a third of the way down, level.
    EXPECT_EQ(rect.x, 0u);
    EXPECT_EQ(rect.y, 0u);
    EXPECT_EQ(rect.width, scene.size);
    EXPECT_GT(rect.height, scene.size / 4);
    EXPECT_LT(rect.height, scene.size / 2);
    size_t kept = 0, drawn = 0;
    for (uint32_t y = 0; y < scene.size; ++y)
      for (uint32_t x = 0; x < scene.size; ++x) {
        const size_t p = 4 * (size_t(y) * scene.size + x);
        const bool inside = y < rect.y + rect.height;
        const std::vector<float>& expected = inside ? whole.rgba : before.rgba;
        for (int c = 0; c < 4; ++c) ASSERT_EQ(covered.rgba[p + c], expected[p + c]) << x << "," << y << " " << c;
        (inside ? drawn : kept) += 1;
        if (y + 3 < rect.height) EXPECT_EQ(whole.rgba[p + 3], 1.0f) << "sky above the sea horizon";
      }
    EXPECT_GT(kept, size_t(scene.size) * scene.size / 2);
    EXPECT_GT(drawn, size_t(scene.size) * scene.size / 4);
  }
}

TEST_F(SkyDome, NonFiniteCameraOrSunIsAnInputError) {
  test::SunScene scene;
  sun::SunPass pass(ctx);
  pass.set_table(*test::scene_table(scene));
  sun::OfflineRenderer renderer(ctx, 16, 16);
  renderer.set_sky(sky::cook(3.0, 0.1, 0.1));
  const sun::SunFrame good = test::scene_frame(test::scene_camera(pass, scene), scene);
  sun::SunFrame bad = good;
  bad.camera.centre_ray.x = NAN;
  EXPECT_THROW(renderer.render(pass, bad), InputError);
  bad = good;
  bad.camera.up = glm::vec4(0.0f);
  EXPECT_THROW(renderer.render(pass, bad), InputError);
  bad = good;
  bad.sun_azimuth = NAN;
  EXPECT_THROW(renderer.render(pass, bad), InputError);
  EXPECT_NO_THROW(renderer.render(pass, good));
}

}  // namespace
