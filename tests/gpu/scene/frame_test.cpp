// The assembled frame on lavapipe: every named scene against its golden (both tone mappers on one scene), and the
// assembly leaving out what a scene does not need.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <iostream>

#include "golden.hpp"
#include "gpu_test.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/scene/frame_lighting.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace {

using morgana::scene::Renderer;
using morgana::scene::Scene;

class Frame : public morgana::test::GpuTest {
 protected:
  morgana::io::Image8 render(Renderer& renderer, Scene s, uint32_t width = 160, uint32_t height = 90) {
    s.width = width;
    s.height = height;
    renderer.set_scene(s);
    const auto frame = morgana::scene::render_offline(ctx, renderer, false);
    morgana::io::Image8 png{frame.width, frame.height, std::vector<uint8_t>(frame.rgba.size())};
    for (size_t i = 0; i < frame.rgba.size(); ++i) png.rgba[i] = uint8_t(std::lround(frame.rgba[i] * 255.0f));
    return png;
  }
  static bool ran(const Renderer& r, const std::string& prefix) {
    const auto& passes = const_cast<Renderer&>(r).report().executed_passes;
    return std::any_of(passes.begin(), passes.end(), [&](const std::string& p) { return p.rfind(prefix, 0) == 0; });
  }
};

// `auto` is `low` on lavapipe: the plain golden is the low preset's, the _high one the high preset's.
TEST_F(Frame, EveryNamedSceneMatchesItsGoldenAtLowAndHigh) {
  for (const std::string& name : morgana::scene::builtin_names()) {
    for (const char* quality : {"auto", "high"}) {
      Renderer renderer(ctx);
      Scene s = morgana::scene::builtin_scene(name);
      s.quality = quality;
      const std::string golden = "scene_" + name + (s.quality == "high" ? "_high" : "");
      const auto result = morgana::test::compare_golden(golden, render(renderer, s));
      EXPECT_TRUE(result.passed) << result.message;
      EXPECT_EQ(renderer.drawn_scene().quality, s.quality == "high" ? "high" : "low");
    }
  }
}

TEST_F(Frame, ThePresetChoosesTheSeasShadingAndAnExplicitKeyBeatsIt) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("default");
  const morgana::io::Image8 low = render(renderer, s, 64, 36);
  EXPECT_EQ(renderer.drawn_scene().ocean.shading, "vertex");
  EXPECT_EQ(renderer.drawn_scene().ocean.fft_size, 128u);
  s.quality = "high";
  const morgana::io::Image8 high = render(renderer, s, 64, 36);
  EXPECT_EQ(renderer.drawn_scene().ocean.shading, "pixel");
  EXPECT_EQ(renderer.drawn_scene().ocean.cascades, 4u);
  EXPECT_TRUE(renderer.report().rebuilt_ocean_spectrum);  // 256² x 4 is a new wave field
  EXPECT_NE(low.rgba, high.rgba);
  s.ocean.fft_size = 64;  // given: beats high's 256
  render(renderer, s, 64, 36);
  EXPECT_EQ(renderer.drawn_scene().ocean.fft_size, 64u);
  EXPECT_EQ(renderer.scene().ocean.cascades, 0u);  // as set: left to the preset
}

TEST_F(Frame, BothToneMappersOnTheDefaultScene) {
  for (const char* op : {"uncharted2", "reinhard"}) {
    Renderer renderer(ctx);
    Scene s = morgana::scene::builtin_scene("default");
    s.tonemap.op = op;
    const auto result = morgana::test::compare_golden(std::string("scene_default_") + op, render(renderer, s));
    EXPECT_TRUE(result.passed) << result.message;
  }
}

TEST_F(Frame, NoOceanMeansNoWavePasses) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("default");
  render(renderer, s, 64, 36);
  EXPECT_TRUE(ran(renderer, "ocean spectrum"));
  s.ocean.enabled = false;
  render(renderer, s, 64, 36);
  EXPECT_FALSE(ran(renderer, "ocean"));
  EXPECT_TRUE(ran(renderer, "tonemap"));
}

// Per-vertex shading (low) places and shades the grid in its compute pass; per-pixel shading (high) has none, and
// neither has one when the camera looks above the sea horizon.
TEST_F(Frame, TheGridLightingPassRunsOnlyForPerVertexShadingOfAVisibleSea) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("default");
  s.quality = "low";
  render(renderer, s, 64, 36);
  EXPECT_TRUE(ran(renderer, "ocean grid lighting"));
  EXPECT_TRUE(ran(renderer, "ocean surface"));
  s.quality = "high";
  render(renderer, s, 64, 36);
  EXPECT_FALSE(ran(renderer, "ocean grid lighting"));
  EXPECT_TRUE(ran(renderer, "ocean surface"));
  s.quality = "low";
  s.camera.pitch_deg = 60.0;
  render(renderer, s, 64, 36);
  EXPECT_FALSE(ran(renderer, "ocean grid lighting"));
}

TEST_F(Frame, NoSunPassWhenTheSunIsBelowTheSeaHorizonInEveryBand) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("default");
  s.sun.elevation_deg = 0.5;
  render(renderer, s, 64, 36);
  EXPECT_TRUE(ran(renderer, "sun.sky+disc"));
  s.sun.elevation_deg = -3.0;
  render(renderer, s, 64, 36);
  EXPECT_FALSE(ran(renderer, "sun.sky+disc"));
  EXPECT_TRUE(ran(renderer, "sun.sky"));
}

TEST_F(Frame, PrecomputationRerunsOnlyWhenItsInputsChange) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("default");
  render(renderer, s, 64, 36);
  EXPECT_TRUE(renderer.report().rebuilt_refraction);
  EXPECT_TRUE(renderer.report().rebuilt_ocean_spectrum);
  EXPECT_TRUE(renderer.report().rebuilt_sky_texture);
  EXPECT_TRUE(ran(renderer, "sky_texture"));
  s.time_s += 1.0;  // the waves move, the sky stays
  render(renderer, s, 64, 36);
  EXPECT_FALSE(renderer.report().rebuilt_sky_texture);
  EXPECT_FALSE(ran(renderer, "sky_texture"));
  {
    // The held texture is the one a fresh renderer writes: the frames agree to the bit.
    const auto held = morgana::scene::render_offline(ctx, renderer, true);
    Renderer fresh_renderer(ctx);
    fresh_renderer.set_scene(renderer.scene());
    const auto fresh = morgana::scene::render_offline(ctx, fresh_renderer, true);
    EXPECT_TRUE(fresh_renderer.report().rebuilt_sky_texture);
    ASSERT_EQ(held.rgba.size(), fresh.rgba.size());
    size_t sky_pixels = 0;
    for (size_t p = 0; p < held.rgba.size() / 4; ++p) {
      sky_pixels += held.rgba[p * 4 + 3] > 0.0f;
      for (int c = 0; c < 4; ++c) ASSERT_EQ(held.rgba[p * 4 + c], fresh.rgba[p * 4 + c]) << "pixel " << p;
    }
    EXPECT_GT(sky_pixels, 64u * 10u);
  }
  s.sun.elevation_deg += 0.1;
  render(renderer, s, 64, 36);
  EXPECT_TRUE(renderer.report().rebuilt_sky_texture);
  EXPECT_FALSE(renderer.report().rebuilt_refraction);
  EXPECT_FALSE(renderer.report().rebuilt_ocean_spectrum);
  s.camera.height_m = 20.0;
  s.ocean.wind_speed_mps = 9.0;
  render(renderer, s, 64, 36);
  EXPECT_TRUE(renderer.report().rebuilt_refraction);
  EXPECT_TRUE(renderer.report().rebuilt_ocean_spectrum);
}

TEST_F(Frame, LinearHdrOutputIsFiniteRadiance) {
  Renderer renderer(ctx);
  Scene s = morgana::scene::builtin_scene("noon");
  s.width = 64;
  s.height = 36;
  renderer.set_scene(s);
  const auto frame = morgana::scene::render_offline(ctx, renderer, true);
  float brightest = 0;
  for (float v : frame.rgba) {
    ASSERT_TRUE(std::isfinite(v));
    brightest = std::max(brightest, v);
  }
  EXPECT_GT(brightest, 0.01f);  // the sky model's units: W m^-2 sr^-1 per channel
  EXPECT_FALSE(ran(renderer, "tonemap"));
}

}  // namespace

namespace {
// The pre-exposure keeps every named scene (and a sun looked at high in the sky) inside RGBA16F, and the radiance
// divided back out is the model's: the disc's colour survives instead of clipping to the format's maximum.
class PreExposure : public morgana::test::GpuTest {};

TEST_F(PreExposure, NothingClipsAndTheDiscKeepsTheModelsColour) {
  std::vector<Scene> scenes;
  for (const std::string& name : morgana::scene::builtin_names()) scenes.push_back(morgana::scene::builtin_scene(name));
  Scene high_sun = morgana::scene::builtin_scene("noon");  // looking at the disc, 30 degrees up, 2 degrees wide
  high_sun.sun.elevation_deg = 30.0;
  high_sun.camera.pitch_deg = 30.0;
  high_sun.camera.fov_deg = 2.0;
  scenes.push_back(high_sun);
  for (Scene s : scenes) {
    s.quality = "high";
    s.width = 160;
    s.height = 90;
    Renderer renderer(ctx);
    renderer.set_scene(s);
    const auto frame = morgana::scene::render_offline_scene(ctx, renderer);
    double stored_max = 0.0;
    size_t brightest = 0;
    for (size_t i = 0; i < frame.rgba.size(); i += 4) {
      ASSERT_TRUE(std::isfinite(frame.rgba[i]) && std::isfinite(frame.rgba[i + 1])) << s.name;
      const double m = std::max({frame.rgba[i], frame.rgba[i + 1], frame.rgba[i + 2]}) * frame.pre_exposure;
      if (m > stored_max) stored_max = m, brightest = i;
    }
    EXPECT_LT(stored_max, 60000.0) << s.name << ": the HDR target's maximum";
    EXPECT_GT(frame.pre_exposure, 0.0);
    EXPECT_LE(frame.pre_exposure, 1.0);
    if (s.camera.pitch_deg == 30.0) {
      const glm::dvec3 model = morgana::ocean::sun_light(s.sky.turbidity, glm::radians(30.0)).radiance;
      const double red_over_green = frame.rgba[brightest] / frame.rgba[brightest + 1];
      EXPECT_NEAR(red_over_green / (model.r / model.g), 1.0, 0.01) << "the disc's R/G against the model's";
      EXPECT_GT(frame.rgba[brightest], 65504.0) << "the absolute radiance exceeds what RGBA16F holds";
      EXPECT_LT(frame.pre_exposure, 1.0);
      std::cout << "pre-exposure " << frame.pre_exposure << ", disc R/G " << red_over_green << " (model "
                << model.r / model.g << "), stored maximum " << stored_max << "\n";
    }
  }
}
}  // namespace

namespace {
// Every named scene's sun, looked at through a 2 degree field (the disc 20+ pixels tall): the EXR's absolute
// radiance at the apparent disc centre has the R/G of the sun pass's CPU reference there (FrameLighting's sun):
// within 0.05% for a high sun; for the reddest low suns (R/G 9-11) the EXR's pixel, which also holds the sky
// under the disc (the model's value does not), measures 1.0-1.3% lower (bound 1.5% there).
TEST_F(PreExposure, EveryNamedScenesDiscHasTheModelsRedOverGreen) {
  int compared = 0;
  for (const std::string& name : morgana::scene::builtin_names()) {
    Scene s = morgana::scene::builtin_scene(name);
    s.quality = "high";
    s.width = 160;
    s.height = 90;
    const morgana::scene::FrameLighting aimed = morgana::scene::frame_lighting(s);
    if (!aimed.sun.visible) continue;  // twilight: the sun is below the sea horizon
    s.camera.yaw_deg = std::fmod(glm::degrees(std::atan2(aimed.sun.direction.x, aimed.sun.direction.y)) + 360.0, 360.0);
    s.camera.pitch_deg = glm::degrees(aimed.sun.apparent_elevation);
    s.camera.fov_deg = 2.0;
    const morgana::scene::FrameLighting lighting = morgana::scene::frame_lighting(s);
    Renderer renderer(ctx);
    renderer.set_scene(s);
    const auto frame = morgana::scene::render_offline_scene(ctx, renderer);
    const morgana::Camera camera = morgana::scene::scene_camera(s);
    size_t centre = 0;
    double nearest = HUGE_VAL;
    for (size_t p = 0; p < size_t(s.width) * s.height; ++p) {
      const glm::dvec3 ray = camera.ray({(p % s.width + 0.5) / s.width, (p / s.width + 0.5) / s.height});
      const double angle = std::acos(std::min(1.0, glm::dot(glm::normalize(ray), lighting.sun.direction)));
      if (angle < nearest) nearest = angle, centre = p;
    }
    if (!(lighting.sun.radiance.g > 0.0)) continue;  // the centre falls between images (omega, green flash)
    const double drawn = frame.rgba[4 * centre] / frame.rgba[4 * centre + 1];
    const double model = lighting.sun.radiance.r / lighting.sun.radiance.g;
    std::cout << name << ": disc centre R/G " << drawn << ", model " << model << "\n";
    EXPECT_NEAR(drawn / model, 1.0, model > 3.0 ? 0.015 : 0.01) << name;
    ++compared;
  }
  EXPECT_GE(compared, 5);
}
}  // namespace

namespace {
class WhiteBalance : public morgana::test::GpuTest {};

// The daylight white balance over the sun's whole range, down to -18 degrees (where the light may be too faint to
// have a colour): every frame is drawn, none skipped, every pixel finite.
TEST_F(WhiteBalance, DaylightFromNoonToAstronomicalTwilight) {
  for (const double elevation : {60.0, 5.0, 0.0, -4.0, -10.0, -18.0}) {
    Scene s = morgana::scene::builtin_scene("twilight");
    s.sun.elevation_deg = elevation;
    s.tonemap.white_balance = "daylight";
    s.width = 64;
    s.height = 36;
    Renderer renderer(ctx);
    renderer.set_scene(s);
    const auto frame = morgana::scene::render_offline(ctx, renderer, false);
    EXPECT_FALSE(frame.report.skipped) << elevation << ": " << frame.report.error;
    for (float v : frame.rgba) ASSERT_TRUE(std::isfinite(v)) << elevation;
  }
}
}  // namespace
