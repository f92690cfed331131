// The foam AOV and the whitecaps' light, in the storm scene at `high`: the AOV marks whitecaps only on the sea,
// foam is brighter than the water around it, and its colour is the illuminant's (sun + sky irradiance from the
// CPU model): warm under the storm's low sun.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <vector>

#include "gpu_test.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/ocean/whitecaps.hpp"
#include "morgana/scene/frame_lighting.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/sky/hosek_wilkie.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace {

using morgana::scene::Renderer;

// CIE xy of linear Rec. 709 RGB (the XYZ matrix of IEC 61966-2-1).
glm::dvec2 chromaticity(const glm::dvec3& rgb) {
  const double x = 0.4124 * rgb.r + 0.3576 * rgb.g + 0.1805 * rgb.b;
  const double y = 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
  const double z = 0.0193 * rgb.r + 0.1192 * rgb.g + 0.9505 * rgb.b;
  return glm::dvec2(x, y) / (x + y + z);
}

double luminance(const glm::dvec3& rgb) { return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b; }

class Foam : public morgana::test::GpuTest {};

TEST_F(Foam, WhitecapsAreBrighterThanTheSeaAroundThemAndTakeTheIlluminantsColour) {
  morgana::scene::Scene scene = morgana::scene::builtin_scene("storm");
  scene.quality = "high";
  scene.width = 320;
  scene.height = 180;
  Renderer renderer(ctx);
  renderer.set_scene(scene);
  const auto frame = morgana::scene::render_offline_scene(ctx, renderer);

  // The illuminant the whitecaps are lit by: the sky's irradiance and the sun's, on a horizontal surface.
  const double elevation = glm::radians(scene.sun.elevation_deg);
  const glm::dvec3 sky = morgana::ocean::sky_irradiance(morgana::sky::cook(scene.sky.turbidity, scene.sky.albedo, elevation));
  // The sun's from the host's directional light (it integrates the disc the sun pass draws, limb darkening included).
  const glm::dvec3 illuminant =
      sky + morgana::scene::frame_lighting(scene).sun.irradiance * std::sin(elevation);
  const glm::dvec2 illuminant_xy = chromaticity(illuminant);

  const morgana::Camera camera = morgana::scene::scene_camera(scene);
  const double sun_azimuth = glm::radians(scene.sun.azimuth_deg);
  std::vector<double> distances_xy;
  const auto pixel = [&](int x, int y) {
    const size_t i = size_t(y) * scene.width + size_t(x);
    return glm::dvec3(frame.rgba[4 * i], frame.rgba[4 * i + 1], frame.rgba[4 * i + 2]);
  };
  // Over the near sea (within 150 m: little haze) the mean coverage; at each foam pixel (most of its footprint
  // whitecap) the foam-free sea within 5 px, and the whitecap's own radiance: the pixel is (1 - f) sea + f white.
  int foam_pixels = 0, foam_off_sea = 0, near_sea = 0, measured = 0, brighter = 0;
  double near_coverage = 0.0, darkest_ratio = HUGE_VAL;
  glm::dvec3 whitecaps{0.0};
  for (int y = 0; y < int(scene.height); ++y)
    for (int x = 0; x < int(scene.width); ++x) {
      const size_t i = size_t(y) * scene.width + size_t(x);
      const float f = frame.foam[i];
      foam_pixels += f > 0.0f;
      foam_off_sea += f > 0.0f && frame.sea[i] == 0.0f;
      if (frame.sea[i] == 0.0f || frame.view_distance_m[i] > 150.0f) continue;
      ++near_sea;
      near_coverage += f;
      // Foam pixels out of the sun's glitter column (there the glittering sea outshines foam, as in photographs).
      const glm::dvec3 ray = camera.ray({(x + 0.5) / scene.width, (y + 0.5) / scene.height});
      const double off_sun = std::abs(std::remainder(std::atan2(ray.x, ray.y) - sun_azimuth, 2.0 * M_PI));
      if (f < 0.5f || off_sun < glm::radians(15.0)) continue;
      // The sea around: the median of each channel (the glitter's few bright facets left out).
      std::vector<double> channels[3];
      for (int dy = -5; dy <= 5; ++dy)
        for (int dx = -5; dx <= 5; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= int(scene.width) || v >= int(scene.height)) continue;
          const size_t j = size_t(v) * scene.width + size_t(u);
          if (frame.sea[j] == 1.0f && frame.foam[j] < 0.05f)
            for (int c = 0; c < 3; ++c) channels[c].push_back(pixel(u, v)[c]);
        }
      if (channels[0].size() < 5) continue;
      ++measured;
      glm::dvec3 around;
      for (int c = 0; c < 3; ++c) {
        std::nth_element(channels[c].begin(), channels[c].begin() + channels[c].size() / 2, channels[c].end());
        around[c] = channels[c][channels[c].size() / 2];
      }
      const glm::dvec3 white = (pixel(x, y) - (1.0 - f) * around) / double(f);
      const double ratio = luminance(white) / luminance(around);
      brighter += ratio > 1.0;
      darkest_ratio = std::min(darkest_ratio, ratio);
      whitecaps += white;
      distances_xy.push_back(glm::length(chromaticity(white) - illuminant_xy));
    }
  near_coverage /= std::max(near_sea, 1);
  std::sort(distances_xy.begin(), distances_xy.end());
  const double median_xy = distances_xy.empty() ? HUGE_VAL : distances_xy[distances_xy.size() / 2];
  const double mean_xy = glm::length(chromaticity(whitecaps) - illuminant_xy);
  const double expected = morgana::ocean::whitecap_coverage(scene.ocean.wind_speed_mps);
  std::cout << "storm at high, 320x180: mean whitecap coverage of the near sea " << near_coverage << " (Monahan 1980 at "
            << scene.ocean.wind_speed_mps << " m/s: " << expected << "); " << measured
            << " foam pixels measured, " << brighter << " brighter than the foam-free sea within 5 px, the darkest at "
            << darkest_ratio << " of it"
            << "; whitecap chromaticity " << chromaticity(whitecaps).x << ", " << chromaticity(whitecaps).y
            << ": " << mean_xy << " from the illuminant's (" << illuminant_xy.x << ", " << illuminant_xy.y
            << "), per pixel median " << median_xy << "\n";
  EXPECT_EQ(foam_off_sea, 0) << "foam only where the ocean covered the pixel";
  EXPECT_GT(near_coverage, 0.5 * expected) << "the whitecap coverage of a gale";
  EXPECT_LT(near_coverage, 1.5 * expected);
  EXPECT_GT(measured, 20);
  // Nearly every one: looking towards a low sun through a gale's haze a few are within 20% darker than the sea
  // around them (49 of 54 brighter, the darkest at 0.85; at 16 sky taps the same: not the taps' error). Before the
  // sea read its sky across the slope lobe, the mirror direction's bright horizon left 28% of them darker.
  EXPECT_GE(100 * brighter, 85 * measured) << "whitecaps brighter than the sea around them; darkest ratio "
                                           << darkest_ratio;
  EXPECT_GT(darkest_ratio, 0.75);
  // Each pixel's whitecap is estimated against the sea around it, not its own: the median pixel and the mean.
  EXPECT_LT(median_xy, 0.03) << "the whitecaps' chromaticity is the illuminant's";
  // The mean 0.011 warmer: within 150 m a turbidity-7 gale's haze adds ~5% of the warm horizon towards the sun.
  EXPECT_LT(mean_xy, 0.015);
  EXPECT_GT(illuminant_xy.x, 0.3127) << "a low sun's light is warmer than D65";
}

TEST_F(Foam, ACalmSeaHasNone) {
  morgana::scene::Scene scene = morgana::scene::builtin_scene("default");
  scene.ocean.wind_speed_mps = 2.0;
  scene.width = 96;
  scene.height = 54;
  Renderer renderer(ctx);
  renderer.set_scene(scene);
  const auto frame = morgana::scene::render_offline_scene(ctx, renderer);
  ASSERT_EQ(frame.foam.size(), size_t(scene.width) * scene.height);
  EXPECT_EQ(*std::max_element(frame.foam.begin(), frame.foam.end()), 0.0f);
  EXPECT_GT(std::count(frame.sea.begin(), frame.sea.end(), 1.0f), 1000);  // there is a sea to have none on
}

}  // namespace
