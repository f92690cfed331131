#pragma once
// Haze between the eye and a point at distance d (docs/design.md §6.7, shaders/common/aerial_perspective.glsl):
// what a host object far out at sea looks like through the air, L_seen = T L_object + L_in.
// Linear sRGB channels at the wavelengths that stand for them (kHazeRgbNm).
#include <glm/vec3.hpp>

#include "morgana/engine/export.hpp"
#include "morgana/sky/hosek_wilkie.hpp"

namespace morgana::sky {

inline constexpr double kHazeRgbNm[3] = {612.0, 549.0, 465.0};  // the sRGB primaries' representative wavelengths

struct Haze {
  glm::dvec3 transmittance{1.0};  // T = exp(-tau), per channel
  glm::dvec3 inscatter{0.0};      // radiance added by the air (the sky model's units)
};

// Sea-level extinction coefficient (1/m), Rayleigh + aerosol, per channel, for a turbidity in [1, 10].
MORGANA_API glm::dvec3 sea_level_extinction(double turbidity);

// Haze along a ray from an eye at eye_height_m (>= 0) in the unit world direction (x east, y north, z up) to
// distance_m (>= 0; +infinity: the sky, or the horizon's for a level or downward ray) under the cooked sky
// (its turbidity; the sky's radiance along the ray without the sun's disc, sky_rgb) for a sun at sun_azimuth
// (rad, clockwise from north). InputError for a negative or NaN distance or height, a direction of length 0.
MORGANA_API Haze haze_to_point(const CookedSky& sky, double sun_azimuth, double eye_height_m,
                               const glm::dvec3& direction, double distance_m);

}  // namespace morgana::sky
