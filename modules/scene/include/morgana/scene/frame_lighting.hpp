#pragma once
// The frame's light for a host's own objects (ships, buoys; docs/integration.md "Lighting host objects"): the sun
// as a directional light, the sky (and the sea below it) as SH9 for diffuse light, and the haze between the eye
// and a point, all from the same models and the same frame inputs the renderer draws the sky, sun and sea with.
#include <glm/vec3.hpp>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/sky/aerial_perspective.hpp"
#include "morgana/sky/hosek_wilkie.hpp"
#include "morgana/sky/sky_sh9.hpp"
#include "morgana/sun/sun_directional_light.hpp"

namespace morgana::scene {

// What haze_to_point needs: the frame's cooked sky (turbidity, the sky's radiance along a ray), the sun's
// azimuth, the eye height, and the sea-level extinction the transmittance comes from.
struct FrameHaze {
  sky::CookedSky sky{};
  double sun_azimuth = 0.0;              // rad, clockwise from north
  double eye_height_m = 0.0;
  glm::dvec3 sea_level_extinction{0.0};  // 1/m per linear-sRGB channel (sky::sea_level_extinction)
};

struct FrameLighting {
  sun::SunDirectionalLight sun;  // the sun pass's disc: apparent direction, radiance, irradiance, visibility
  sky::SkySh9 sky;               // the cooked sky above, the ocean's flat-sea mean radiance below (Sh9Below)
  FrameHaze haze;
};

// The scene's lighting at its time (scene.time_s), with the refraction table for its eye height (the one the
// renderer uses for the frame). sun_box: the frame's SunPass::apparent_extent, when the caller has it (it saves
// scanning the table again, most of the cost); null: computed here. Throws InputError for an invalid scene.
MORGANA_API FrameLighting frame_lighting(const Scene& scene, const atmosphere::RefractionTable& table,
                                         const sun::ApparentBox* sun_box = nullptr);
// The same with the table built here for the camera's height (blocking: a tool's, not a frame's, cost).
MORGANA_API FrameLighting frame_lighting(const Scene& scene);

// Transmittance and in-scattered radiance from the eye to the point at distance_m (>= 0, may be infinite) along
// the world direction (x east, y north, z up): seen = transmittance x object + inscatter.
MORGANA_API sky::Haze haze_to_point(const FrameLighting& lighting, const glm::dvec3& direction, double distance_m);

}  // namespace morgana::scene
