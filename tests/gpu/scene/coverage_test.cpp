// Coverage at every view: stratified cameras over the whole allowed range (eye 0.5 m .. 2 km and above half the
// significant wave height, pitch -89..89 deg, field of view 0.1..120 deg, any yaw) x the four profiles x winds
// 0/10/30 m/s, at low and high, 64x36. Every pixel whose ray lies below the frame's sea horizon must be sea
// (the EXR's `sea` AOV: the ocean wrote its depth); sea above it (crests over the line) is counted. A subset is also
// rendered at `reference` on the same waves: no row of the sea may differ from it by more than 50% in mean
// luminance (a wrongly coloured band).
// MORGANA_COVERAGE_CAMERAS sets the number of cameras: 120 in the default run (10 per profile and wind), 504 in the
// `slow` one (ctest -L slow: 42 per profile and wind).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "gpu_test.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/scene/scene_waves.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace {

using morgana::scene::Renderer;
using morgana::scene::Scene;
constexpr uint32_t kWidth = 64, kHeight = 36;
constexpr double kFetchKm = 1000.0;  // a long fetch: the highest seas each wind raises

struct Case {
  std::string profile;
  double wind = 0, height = 0, yaw = 0, pitch = 0, fov = 0;
};

uint32_t camera_count() {
  const char* env = std::getenv("MORGANA_COVERAGE_CAMERAS");
  return env ? uint32_t(std::max(12, std::atoi(env))) : 120u;
}

double lowest_eye(double wind) {
  Scene s;
  s.ocean.wind_speed_mps = wind;
  s.ocean.fetch_km = kFetchKm;
  return std::max(0.5, morgana::scene::lowest_eye_height_m(s.ocean) * 1.01);
}

// 12 blocks (profile x wind) of stratified cameras: pitch and log(fov) stratified in the block, eye heights
// log-uniform from the lowest allowed to 2 km on a few levels (each level is one refraction table), yaw random.
std::vector<Case> cases(uint32_t count) {
  const std::vector<double> winds{0.0, 10.0, 30.0};
  const std::vector<std::string> profiles = morgana::atmosphere::builtin_profile_names();
  const uint32_t per_block = count / uint32_t(profiles.size() * winds.size());
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Case> out;
  for (const std::string& profile : profiles)
    for (double wind : winds) {
      const double lowest = lowest_eye(wind);
      std::vector<uint32_t> fov_strata(per_block);
      for (uint32_t i = 0; i < per_block; ++i) fov_strata[i] = i;
      std::shuffle(fov_strata.begin(), fov_strata.end(), random);
      for (uint32_t i = 0; i < per_block; ++i) {
        Case c;
        c.profile = profile;
        c.wind = wind;
        const int level = int(i % 5);  // 5 eye heights per block
        c.height = std::min(2000.0, lowest * std::pow(2000.0 / lowest, level / 4.0));
        c.yaw = 360.0 * unit(random);
        c.pitch = -89.0 + 178.0 * (i + unit(random)) / per_block;
        c.fov = 0.1 * std::pow(1200.0, (fov_strata[i] + unit(random)) / per_block);
        out.push_back(c);
      }
    }
  return out;
}

Scene scene_of(const Case& c, const char* quality) {
  Scene s = morgana::scene::builtin_scene("default");
  s.quality = quality;
  s.width = kWidth;
  s.height = kHeight;
  s.atmosphere.profile = c.profile;
  s.ocean.wind_speed_mps = c.wind;
  s.ocean.fetch_km = kFetchKm;
  s.camera.height_m = c.height;
  s.camera.yaw_deg = c.yaw;
  s.camera.pitch_deg = c.pitch;
  s.camera.fov_deg = c.fov;
  s.sun.elevation_deg = 2.0;
  s.sun.azimuth_deg = 250.0;
  return s;
}

double luminance(const std::vector<float>& rgba, size_t i) {
  return 0.2126 * rgba[4 * i] + 0.7152 * rgba[4 * i + 1] + 0.0722 * rgba[4 * i + 2];
}

struct Coverage {
  size_t holes = 0;          // below the sea horizon, not sea
  size_t crests = 0;         // above it, sea
  size_t below = 0;          // pixels below the sea horizon
  std::string first_hole;    // where the first hole was
};

// Pixels whose rays lie clearly below (or above) the sea horizon: more than 1.5 pixels from it.
Coverage coverage(const morgana::scene::OfflineScene& frame, const Scene& s, double sea_horizon) {
  const morgana::Camera camera = morgana::scene::scene_camera(s);
  const double margin = 1.5 * camera.gpu().position.w;
  Coverage c;
  for (uint32_t y = 0; y < frame.height; ++y)
    for (uint32_t x = 0; x < frame.width; ++x) {
      const size_t i = size_t(y) * frame.width + x;
      const double altitude = std::asin(camera.ray({(x + 0.5) / frame.width, (y + 0.5) / frame.height}).z);
      if (altitude < sea_horizon - margin) {
        ++c.below;
        if (frame.sea[i] != 1.0f) {
          if (c.holes++ == 0) c.first_hole = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
        } else if (!std::isfinite(luminance(frame.rgba, i)) || luminance(frame.rgba, i) < 0.0) {
          if (c.holes++ == 0) c.first_hole = "non-finite radiance at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
        }
      } else if (altitude > sea_horizon + margin && frame.sea[i] == 1.0f) {
        ++c.crests;
      }
    }
  return c;
}

// The largest relative difference of a row's mean sea luminance against the reference's (rows with at least a
// quarter of their pixels sea in both).
double worst_row(const morgana::scene::OfflineScene& frame, const morgana::scene::OfflineScene& reference) {
  double worst = 0.0;
  for (uint32_t y = 0; y < frame.height; ++y) {
    double sum = 0, ref_sum = 0;
    uint32_t n = 0;
    for (uint32_t x = 0; x < frame.width; ++x) {
      const size_t i = size_t(y) * frame.width + x;
      if (frame.sea[i] != 1.0f || reference.sea[i] != 1.0f) continue;
      sum += luminance(frame.rgba, i);
      ref_sum += luminance(reference.rgba, i);
      ++n;
    }
    if (n < frame.width / 4 || ref_sum <= 0.0) continue;
    worst = std::max(worst, std::abs(sum / ref_sum - 1.0));
  }
  return worst;
}

std::string describe(const Case& c) {
  return c.profile + " wind " + std::to_string(c.wind) + " m/s, eye " + std::to_string(c.height) + " m, yaw " +
         std::to_string(c.yaw) + ", pitch " + std::to_string(c.pitch) + ", fov " + std::to_string(c.fov);
}

class ViewCoverage : public morgana::test::GpuTest {};

TEST_F(ViewCoverage, EveryPixelBelowTheSeaHorizonIsSeaAtEveryViewAndPreset) {
  const std::vector<Case> all = cases(camera_count());
  ASSERT_GE(all.size(), 12u);
  size_t below = 0, holes = 0, crests = 0, compared = 0;
  double worst_row_error = 0.0;
  for (const char* quality : {"low", "high"}) {
    Renderer renderer(ctx);
    for (size_t k = 0; k < all.size(); ++k) {
      const Case& c = all[k];
      const Scene s = scene_of(c, quality);
      renderer.set_scene(s);
      const morgana::scene::OfflineScene frame = morgana::scene::render_offline_scene(ctx, renderer);
      const Coverage cov = coverage(frame, s, frame.report.sea_horizon_rad);
      EXPECT_EQ(cov.holes, 0u) << quality << ": " << describe(c) << ": " << cov.holes << " of " << cov.below
                               << " pixels below the sea horizon are not sea, the first at " << cov.first_hole;
      below += cov.below;
      holes += cov.holes;
      crests += cov.crests;
      // Every 12th camera (one per block and quality) against the reference preset.
      if (k % 12 == 0 && cov.below > 0) {
        // The reference's shading, grid and sky on the preset's own wave field (the same waves: a telephoto view
        // of another realisation would differ by its glitter, not by an error).
        Scene reference_scene = scene_of(c, "reference");
        reference_scene.ocean.fft_size = renderer.drawn_scene().ocean.fft_size;
        reference_scene.ocean.cascades = renderer.drawn_scene().ocean.cascades;
        Renderer reference_renderer(ctx);
        reference_renderer.set_scene(reference_scene);
        const auto reference = morgana::scene::render_offline_scene(ctx, reference_renderer);
        const double row_error = worst_row(frame, reference);
        EXPECT_LE(row_error, 0.5) << quality << ": " << describe(c);
        worst_row_error = std::max(worst_row_error, row_error);
        ++compared;
      }
    }
  }
  EXPECT_GT(below, 0u);
  std::cout << "coverage: " << all.size() << " cameras x {low, high}, " << below
            << " pixels below the sea horizon, " << holes << " of them not sea; " << crests << " sea pixels above it (crests); worst row "
            << "against reference " << worst_row_error << " over " << compared << " comparisons\n";
}

// Looking level from 5 m through a 40 deg field (Fig. 4.2's view), the bottom rows see the sea ~14 m away, where a
// crest rises over the level sea by several pixels: the displaced grid must reach below the screen by that much, or
// the underlay (the undisplaced sea drawn at the far depth behind it) shows through in flat triangles.
TEST_F(ViewCoverage, ANearLevelViewsBottomRowsAreTheDisplacedSea) {
  Scene s = morgana::scene::builtin_scene("default");
  s.quality = "high";
  s.width = 320;
  s.height = 180;
  s.sun.elevation_deg = 1.0;
  s.sky.turbidity = 2.0;
  s.camera = {.height_m = 5.0, .yaw_deg = 270.0, .pitch_deg = 0.0, .fov_deg = 40.0};
  Renderer renderer(ctx);
  renderer.set_scene(s);
  const morgana::scene::OfflineScene frame = morgana::scene::render_offline_scene(ctx, renderer);
  int sea = 0, underlay = 0;
  for (uint32_t y = s.height * 3 / 4; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      const size_t i = size_t(y) * s.width + x;
      sea += frame.sea[i] == 1.0f;
      underlay += frame.sea[i] == 1.0f && !(frame.view_distance_m[i] < 1000.0f);  // the sea is 10-30 m away there
    }
  std::cout << "bottom quarter: " << sea << " sea pixels, " << underlay << " of them the underlay\n";
  EXPECT_EQ(sea, int(s.width * (s.height - s.height * 3 / 4)));
  EXPECT_EQ(underlay, 0);
}

TEST_F(ViewCoverage, AnEyeAmongTheCrestsIsRefusedNamingTheWaveHeight) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("storm");
  s.ocean.wind_speed_mps = 30.0;
  s.camera.height_m = 2.0;
  try {
    renderer.set_scene(s);
    FAIL() << "a 2 m eye in a 30 m/s sea was accepted";
  } catch (const morgana::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("camera.height_m: 2"), std::string::npos) << message;
    EXPECT_NE(message.find("significant wave height"), std::string::npos) << message;
  }
  s.camera.height_m = lowest_eye(30.0) * 1.01;
  EXPECT_NO_THROW(renderer.set_scene(s));
}

}  // namespace
