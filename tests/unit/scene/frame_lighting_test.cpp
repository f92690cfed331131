// The frame's lighting for host objects: the same sky, sun and sea light the renderer draws with.
#include <gtest/gtest.h>

#include <cmath>

#include "morgana/engine/camera.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/scene/frame_lighting.hpp"
#include "morgana/sun/sun_reference.hpp"

namespace {

using namespace morgana;
constexpr double kDeg = M_PI / 180.0;

// The default scene (sun 0.45 deg below the true horizon, flattened on the sea), noon and twilight.
TEST(FrameLighting, TheRenderersSkySunAndSea) {
  for (const char* name : {"default", "noon", "twilight"}) {
    const scene::Scene s = scene::load_scene(name);
    const scene::FrameLighting l = scene::frame_lighting(s);
    // The ocean's up irradiance is the host's (same cooked sky, same quadrature).
    const glm::dvec3 ocean = ocean::sky_irradiance(l.haze.sky);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(l.sky.up_irradiance[c], ocean[c], 1e-12 * ocean[c]) << name;
    // The SH's irradiance facing up is close to the exact one (order-2 truncation, tests/unit/sky).
    const glm::dvec3 up = sky::sh9_irradiance(l.sky.radiance, {0, 0, 1});  // the sea adds nothing facing up
    EXPECT_NEAR(up.g, l.sky.up_irradiance.g, 0.06 * l.sky.up_irradiance.g) << name;
    EXPECT_GT(l.sky.sea_radiance.b, 0.0);
    EXPECT_NEAR(glm::length(l.sun.direction), 1.0, 1e-12);
    EXPECT_NEAR(std::atan2(l.sun.direction.x, l.sun.direction.y), std::remainder(s.sun.azimuth_deg * kDeg, 2 * M_PI),
                1e-9);
    const bool visible = std::string(name) != "twilight";
    EXPECT_EQ(l.sun.visible, visible) << name;
    if (visible) {
      EXPECT_GT(l.sun.apparent_elevation, s.sun.elevation_deg * kDeg) << name;
      EXPECT_GT(l.sun.irradiance.r, 0.0) << name;
      // ocean::sun_light, the sea's own disc model (RGB extinction fitted above 10 deg), against the sun pass's
      // (per band through the table): reported, not the light's source.
      const glm::dvec3 sea_sun = ocean::sun_light(s.sky.turbidity, s.sun.elevation_deg * kDeg).radiance;
      std::printf("%s: sun radiance (%.4g %.4g %.4g), ocean::sun_light's (%.4g %.4g %.4g)\n", name, l.sun.radiance.r,
                  l.sun.radiance.g, l.sun.radiance.b, sea_sun.r, sea_sun.g, sea_sun.b);
    } else {
      EXPECT_EQ(l.sun.irradiance, glm::dvec3(0.0));
    }
  }
}

TEST(FrameLighting, HazeToAPoint) {
  const scene::FrameLighting l = scene::frame_lighting(scene::load_scene("default"));
  const glm::dvec3 towards = direction_from_angles(0.5, 0.0);
  const sky::Haze none = scene::haze_to_point(l, towards, 0.0);
  EXPECT_EQ(none.transmittance, glm::dvec3(1.0));
  const sky::Haze ship = scene::haze_to_point(l, towards, 5000.0);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(ship.transmittance[c], std::exp(-l.haze.sea_level_extinction[c] * 5000.0 *
                                                std::exp(-l.haze.eye_height_m / 1200.0)),
                0.05 * ship.transmittance[c]);  // level ray: sea-level air (the aerosol's 10 m lift aside)
  EXPECT_GT(ship.inscatter.r, 0.0);
}

}  // namespace
