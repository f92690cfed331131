#pragma once
// What the surface pass needs to know about the light, computed on the CPU in double from the sky module's
// Hosek-Wilkie models ([Zhang 2015] §3.3.2): the sun's disc radiance with its extinction, and the sky's irradiance.
#include <array>
#include <glm/vec3.hpp>

#include "morgana/engine/export.hpp"
#include "morgana/sky/hosek_wilkie.hpp"

namespace morgana::ocean {

// The sun's disc radiance (linear sRGB, the sky model's units) after extinction at `reference_air_mass`, and the
// extinction per unit relative air mass, so a refracted ray of air mass m sees radiance * exp(-optical_depth
// (m - reference_air_mass)): the lower rows of a mirage are redder. limb_darkening[i]: the coefficient c_i per
// channel of the disc's limb darkening, radiance(mu) / radiance = sum_i c_i mu^i (the model's per-band
// polynomials carried through the colour conversion, which is linear: exact where the channel is in gamut).
struct SunLight {
  glm::dvec3 radiance{0.0};
  double reference_air_mass = 1.0;
  glm::dvec3 optical_depth{0.0};
  std::array<glm::dvec3, 6> limb_darkening{glm::dvec3(1.0)};  // default: no darkening
};

// From sky::solar_spectrum (disc centre) at the sun's true elevation (rad, [-pi/2, pi/2]; the fit covers
// [0, pi/2], a sun below the horizon gets the horizon's disc, dimmed by its mirage's air mass in the shader) and
// the slope of ln L against Kasten & Young's air mass over 10 degrees above it. Throws InputError outside the
// ranges of sky::solar_radiance. Channels are floored at 1e-6 of the brightest (a low sun's linear-sRGB blue is
// negative: out of gamut).
MORGANA_API SunLight sun_light(double turbidity, double sun_true_elevation);

// The disc's mean radiance: `radiance` times the mean of its limb darkening over the disc
// (ocean_disc_limb_darkening, shaders/common/ocean_brdf.glsl). Radiance x solid angle is the sun's irradiance.
MORGANA_API glm::dvec3 disc_mean_radiance(const SunLight& light);

// Irradiance of the sky dome on a horizontal surface, E = integral of L cos(theta) over the upper hemisphere, in
// the sky model's units x sr: sky::sky_sh9's quadrature (Gauss-Legendre 12 x 24 mirrored, 288 evaluations; within
// 0.03% of a 360 x 720 midpoint rule). L_sea = sea colour x E / pi (eq. 3.18).
MORGANA_API glm::dvec3 sky_irradiance(const sky::CookedSky& sky);

}  // namespace morgana::ocean
