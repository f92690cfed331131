// Measurements on rendered sun images (docs/design.md §8): the flattening of the disc touching the horizon against the
// table's prediction, the green flash frame, GPU against the CPU reference, the pass left out below the horizon,
// and no NaN/Inf from 90 deg down to 2 deg below the sea horizon for every built-in profile.
#include <gtest/gtest.h>

#include <cmath>

#include "golden.hpp"
#include "gpu_test.hpp"
#include "morgana/atmosphere/transfer_curve.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/sun/green_flash.hpp"
#include "morgana/sun/sun_reference.hpp"
#include "sun_scene.hpp"

namespace {

using namespace morgana;

// The sun's own contribution: the frame minus the same view with the sun out of sight (the sky pass depends on
// the sun's azimuth and the sky texture only, so it is identical).
std::vector<double> sun_only(Context& ctx, sun::SunPass& pass, const test::SunScene& scene, const Camera& camera,
                             sun::OfflineFrame* full = nullptr) {
  sun::OfflineRenderer renderer(ctx, scene.size, scene.size);
  renderer.set_sky(sky::cook(scene.turbidity, 0.1, 0.0));
  sun::SunFrame frame = test::scene_frame(camera, scene);
  const sun::OfflineFrame with = renderer.render(pass, frame);
  frame.sun_elevation = glm::radians(-10.0);
  const sun::OfflineFrame without = renderer.render(pass, frame);
  EXPECT_EQ(std::count(without.executed_passes.begin(), without.executed_passes.end(), "sun.sky+disc"), 0);
  std::vector<double> out(with.rgba.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = double(with.rgba[i]) - double(without.rgba[i]);
  if (full) *full = with;
  return out;
}

double luminance(const std::vector<double>& rgba, size_t pixel) {
  return 0.2126 * rgba[pixel * 4] + 0.7152 * rgba[pixel * 4 + 1] + 0.0722 * rgba[pixel * 4 + 2];
}

using SunMeasure = test::GpuTest;

TEST_F(SunMeasure, FlatteningAtHorizonMatchesTable) {
  test::SunScene scene{"standard", 0.0, 0.0, 270.0, 0.2, 1.2, 128};
  const auto table = test::scene_table(scene);
  const size_t green = table->green_band();
  const double lower_limb_apparent = 1e-6;  // the lower limb sits on the (apparent 0) horizon
  scene.sun_elevation_deg = glm::degrees(table->lookup(green, lower_limb_apparent).true_altitude + sky::kSolarRadius);
  const double predicted = atmosphere::flattening(*table, green, lower_limb_apparent, 2.0 * sky::kSolarRadius);
  sun::SunPass pass(ctx);
  pass.set_table(*table);
  const Camera camera = test::scene_camera(pass, scene);
  const std::vector<double> s = sun_only(ctx, pass, scene, camera);
  // A pixel is lit when its centre lies within half a pixel of true angle of the disc (the anti-aliased edge), so
  // a count of lit pixels overstates the width by one pixel (two edges) and the height by half a pixel over the
  // slope d(true)/d(apparent) at the upper limb (the lower limb is cut by the sea horizon, which has no soft edge).
  int width = 0, height = 0;
  for (uint32_t y = 0; y < scene.size; ++y) {
    int row = 0;
    for (uint32_t x = 0; x < scene.size; ++x) row += luminance(s, y * scene.size + x) > 0.0;
    width = std::max(width, row);
  }
  for (uint32_t x = 0; x < scene.size; ++x) {
    int column = 0;
    for (uint32_t y = 0; y < scene.size; ++y) column += luminance(s, y * scene.size + x) > 0.0;
    height = std::max(height, column);
  }
  const double upper_limb = lower_limb_apparent + predicted * 2.0 * sky::kSolarRadius, step = 1e-5;
  const double slope = (table->lookup(green, upper_limb + step).true_altitude -
                        table->lookup(green, upper_limb - step).true_altitude) / (2.0 * step);
  const double measured_width = width - 1.0, measured_height = height - 0.5 / slope;
  std::printf("flattening: predicted %.4f, measured %.1f / %.1f px = %.4f\n", predicted, measured_height,
              measured_width, measured_height / measured_width);
  EXPECT_NEAR(predicted, 0.8, 0.1);  // the classic horizon flattening (~0.8 vertical/horizontal)
  EXPECT_NEAR(measured_height, predicted * measured_width, 1.0);
  const double pixel = glm::radians(scene.fov_deg) / scene.size;
  EXPECT_NEAR(measured_width * pixel, 2.0 * sky::kSolarRadius, 1.5 * pixel);
}

TEST_F(SunMeasure, GreenFlashFrameIsGreenOnTop) {
  test::SunScene scene{"thesis-inferior", 5.0, 0.0, 270.0, 0.0, 0.1, 128};
  const auto table = test::scene_table(scene);
  const sun::GreenFlash flash = sun::measure_green_flash(*table, sky::kSolarRadius, 0.25);
  ASSERT_GT(flash.true_extent, 0.0);
  const size_t red = 8, green = 9;  // 612 and 549 nm in the default bands
  ASSERT_EQ(table->bands_nm[red], 612.0);
  // The upper limb between the red band's last light and the green band's: only green images it.
  const double upper_limb = flash.bands[green].lowest_true_altitude + 0.5 * flash.true_extent;
  scene.sun_elevation_deg = glm::degrees(upper_limb - sky::kSolarRadius);
  scene.view_pitch_deg = glm::degrees(flash.bands[green].apparent_altitude);
  sun::SunPass pass(ctx);
  pass.set_table(*table);
  const Camera camera = test::scene_camera(pass, scene);
  sun::OfflineFrame full;
  const std::vector<double> s = sun_only(ctx, pass, scene, camera, &full);
  double r = 0, g = 0, b = 0;
  for (size_t p = 0; p < s.size() / 4; ++p) r += s[p * 4], g += s[p * 4 + 1], b += s[p * 4 + 2];
  std::printf("green flash frame: sun-only sum r %.4g g %.4g b %.4g\n", r, g, b);
  EXPECT_GT(g, 0.0);
  EXPECT_GT(g, 1.5 * r) << "the last sliver is green";
  const auto result = test::compare_golden("sun_green_flash", {full.width, full.height, sun::log_display(full.rgba)});
  EXPECT_TRUE(result.passed) << result.message;
}

TEST_F(SunMeasure, GpuMatchesCpuReference) {
  test::SunScene scene{"thesis-inferior", 5.0, -0.28, 270.0, -0.1, 1.0, 64};
  const auto table = test::scene_table(scene);
  sun::SunPass pass(ctx);
  pass.set_table(*table);
  const Camera camera = test::scene_camera(pass, scene);
  const std::vector<double> s = sun_only(ctx, pass, scene, camera);
  const std::vector<sun::SunBand> bands = sun::sun_bands(table->bands_nm, scene.turbidity);
  const double pixel = camera.fov_y / camera.height_px;
  double gpu_total = 0, cpu_total = 0;
  int compared = 0, close = 0;
  for (uint32_t y = 0; y < scene.size; ++y)
    for (uint32_t x = 0; x < scene.size; ++x) {
      const glm::dvec3 d = camera.ray({(x + 0.5) / scene.size, (y + 0.5) / scene.size});
      const glm::dvec3 cpu = sun::sun_image_rgb(*table, bands, std::asin(d.z), std::atan2(d.x, d.y),
                                                glm::radians(scene.sun_elevation_deg), glm::radians(scene.sun_azimuth_deg), pixel);
      const size_t p = size_t(y) * scene.size + x;
      gpu_total += s[p * 4 + 1], cpu_total += cpu.y;
      if (cpu.y <= 0.0) continue;
      ++compared;
      close += std::abs(s[p * 4 + 1] - cpu.y) <= 0.02 * cpu.y;
    }
  std::printf("GPU vs CPU: green totals %.6g / %.6g, %d of %d lit pixels within 2%%\n", gpu_total, cpu_total, close, compared);
  ASSERT_GT(compared, 100);
  EXPECT_NEAR(gpu_total, cpu_total, 0.01 * cpu_total);
  EXPECT_GE(close, 0.95 * compared);  // the rest: edge pixels where float and double fall on either side
}

TEST_F(SunMeasure, NoSunPassBelowTheSeaHorizon) {
  test::SunScene scene{"standard", 0.0, -3.0, 270.0, 0.0, 4.0, 32};
  sun::SunPass pass(ctx);
  pass.set_table(*test::scene_table(scene));
  const Camera camera = test::scene_camera(pass, scene);
  EXPECT_FALSE(pass.visible(test::scene_frame(camera, scene)));
  const sun::OfflineFrame frame = test::render_scene(ctx, pass, scene);
  EXPECT_EQ(frame.executed_passes, (std::vector<std::string>{"sun.sky", "readback"}));
}

TEST_F(SunMeasure, FiniteFromZenithToBelowTheSeaHorizon) {
  for (const std::string& profile : atmosphere::builtin_profile_names()) {
    const double observer = atmosphere::builtin_profile(profile).default_observer_height_m;
    test::SunScene scene{profile, observer, 90.0, 270.0, NAN, 3.0, 24};
    const auto table = test::scene_table(scene);
    sun::SunPass pass(ctx);
    pass.set_table(*table);
    const double lowest = glm::degrees(*std::min_element(table->sea_horizon.begin(), table->sea_horizon.end())) - 2.0;
    int rendered = 0;
    for (double e = 90.0; e >= lowest; e -= (e > 5.0 ? 15.0 : e > 1.0 ? 1.0 : 0.2)) {
      scene.sun_elevation_deg = e;
      scene.view_pitch_deg = std::max(e, -1.0);
      const sun::OfflineFrame frame = test::render_scene(ctx, pass, scene);
      for (float v : frame.rgba) ASSERT_TRUE(std::isfinite(v)) << profile << " at " << e << " deg";
      rendered += std::count(frame.executed_passes.begin(), frame.executed_passes.end(), "sun.sky+disc");
    }
    EXPECT_GT(rendered, 5) << profile;
  }
}

}  // namespace
