#include "morgana/sky/aerial_perspective.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>

#include "morgana/engine/error.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::sky {

glm::dvec3 sea_level_extinction(double turbidity) {
  require_range("turbidity", turbidity, 1.0, 10.0);
  glm::dvec3 beta;
  for (int c = 0; c < 3; ++c)
    beta[c] = glsl::haze_rayleigh_coefficient(kHazeRgbNm[c]) + glsl::haze_aerosol_coefficient(kHazeRgbNm[c], turbidity);
  return beta;
}

Haze haze_to_point(const CookedSky& sky, double sun_azimuth, double eye_height_m, const glm::dvec3& direction,
                   double distance_m) {
  require_range("eye height (m)", eye_height_m, 0.0, 1e5);
  if (!(distance_m >= 0.0)) throw InputError("distance (m) = " + std::to_string(distance_m) + " must be >= 0");
  const double length = glm::length(direction);
  if (!(length > 0.0) || !std::isfinite(length))
    throw InputError("direction: must be finite and of non-zero length");
  const glm::dvec3 d = direction / length;
  const double s = d.z;
  const bool endless = distance_m == std::numeric_limits<double>::infinity();
  using glsl::HAZE_AEROSOL_SCALE_HEIGHT_M, glsl::HAZE_RAYLEIGH_SCALE_HEIGHT_M;
  const auto equivalent = [&](double scale_height) {
    return endless ? glsl::haze_escape_length(eye_height_m, s, scale_height)
                   : glsl::haze_equivalent_length(eye_height_m, s, distance_m, scale_height);
  };
  const double rayleigh = equivalent(HAZE_RAYLEIGH_SCALE_HEIGHT_M), aerosol = equivalent(HAZE_AEROSOL_SCALE_HEIGHT_M);
  const double rayleigh_escape = glsl::haze_escape_length(eye_height_m, s, HAZE_RAYLEIGH_SCALE_HEIGHT_M);
  const double aerosol_escape = glsl::haze_escape_length(eye_height_m, s, HAZE_AEROSOL_SCALE_HEIGHT_M);
  const double theta = std::acos(std::clamp(s, -1.0, 1.0));
  const double phi = (d.x == 0.0 && d.y == 0.0) ? 0.0 : std::atan2(d.x, d.y) - sun_azimuth;
  const glm::dvec3 sky_radiance = sky_rgb(sky, theta, phi);
  Haze haze;
  for (int c = 0; c < 3; ++c) {
    const double nm = kHazeRgbNm[c];
    haze.transmittance[c] = std::exp(-glsl::haze_optical_depth(nm, sky.turbidity, rayleigh, aerosol));
    const double escape = std::exp(-glsl::haze_optical_depth(nm, sky.turbidity, rayleigh_escape, aerosol_escape));
    haze.inscatter[c] = sky_radiance[c] * glsl::haze_inscatter_fraction(haze.transmittance[c], escape);
  }
  return haze;
}

}  // namespace morgana::sky
