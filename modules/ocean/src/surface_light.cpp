#include "morgana/ocean/surface_light.hpp"

#include <algorithm>
#include <cmath>

#include "morgana/engine/error.hpp"
#include "morgana/sky/colour.hpp"
#include "morgana/sky/sky_sh9.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::ocean {

namespace {
constexpr double kPi = 3.14159265358979323846, kDegree = kPi / 180.0;

// Kasten & Young (1989), the air mass the refraction table uses above its switch.
double air_mass(double altitude) {
  return 1.0 / (std::sin(altitude) + 0.50572 * std::pow(altitude / kDegree + 6.07995, -1.6364));
}

// A low sun's spectrum lies outside the sRGB gamut (its linear blue is negative); the shader multiplies the
// radiance by extinction factors, so each channel is kept positive: floored at 1e-6 of the brightest one.
glm::dvec3 disc_centre_rgb(double turbidity, double elevation) {
  const glm::dvec3 rgb = sky::spectrum_to_linear_srgb(sky::solar_spectrum(turbidity, elevation, 0.0));
  const double floor = 1e-6 * std::max({rgb.r, rgb.g, rgb.b, 1e-300});
  return glm::max(rgb, glm::dvec3(floor));
}
// Per channel c_i = RGB(S c_i(lambda)) / RGB(S) for the disc-centre spectrum S. A channel the spectrum leaves out
// of gamut (a low sun's blue) has no meaningful ratio; it takes green's (its radiance is floored to ~0 anyway).
std::array<glm::dvec3, 6> channel_limb_darkening(const sky::Spectrum& centre) {
  const glm::dvec3 centre_rgb = sky::spectrum_to_linear_srgb(centre);
  std::array<sky::Spectrum, 6> weighted{};
  for (int band = 0; band < sky::kSpectralBands; ++band) {
    const std::array<double, 6> c = sky::solar_limb_coefficients(band);
    // The centre spectrum holds the darkening at mu = 1, sum c_i: 1 to within the tables' rounding, or 0 where
    // the model has no disc data (its UV band: the centre is 0 there too).
    const double at_centre = c[0] + c[1] + c[2] + c[3] + c[4] + c[5];
    for (int i = 0; i < 6; ++i) weighted[i][band] = at_centre > 0.0 ? centre[band] * c[i] / at_centre : 0.0;
  }
  std::array<glm::dvec3, 6> limb{};
  if (!(centre_rgb.g > 0.0)) {  // no disc light at all (a hazy sun on the horizon): the 560 nm band's shape
    const std::array<double, 6> c = sky::solar_limb_coefficients(6);
    for (int i = 0; i < 6; ++i) limb[i] = glm::dvec3(c[i] / (c[0] + c[1] + c[2] + c[3] + c[4] + c[5]));
    return limb;
  }
  const double brightest = std::max({centre_rgb.r, centre_rgb.g, centre_rgb.b});
  for (int i = 0; i < 6; ++i) {
    const glm::dvec3 rgb = sky::spectrum_to_linear_srgb(weighted[i]);
    for (int c = 0; c < 3; ++c) {
      const int from = centre_rgb[c] > 1e-3 * brightest ? c : 1;
      limb[i][c] = rgb[from] / centre_rgb[from];
    }
  }
  return limb;
}
}  // namespace

SunLight sun_light(double turbidity, double sun_true_elevation) {
  require_range("sun true elevation (rad)", sun_true_elevation, -kPi / 2, kPi / 2);
  const double reference = std::clamp(sun_true_elevation, 0.0, kPi / 2);
  const double other = reference <= 80 * kDegree ? reference + 10 * kDegree : reference - 10 * kDegree;
  SunLight light;
  light.radiance = disc_centre_rgb(turbidity, reference);
  light.limb_darkening = channel_limb_darkening(sky::solar_spectrum(turbidity, reference, 0.0));
  light.reference_air_mass = air_mass(reference);
  // L = L0 exp(-tau m): tau from the lower (more air) and the higher of the two elevations.
  const glm::dvec3 other_radiance = disc_centre_rgb(turbidity, other);
  const bool other_higher = other > reference;
  const glm::dvec3 low = other_higher ? light.radiance : other_radiance;
  const glm::dvec3 high = other_higher ? other_radiance : light.radiance;
  const double air_mass_step = air_mass(std::min(reference, other)) - air_mass(std::max(reference, other));
  for (int c = 0; c < 3; ++c)
    light.optical_depth[c] = std::max(std::log(high[c] / low[c]) / air_mass_step, 0.0);
  return light;
}

glm::dvec3 disc_mean_radiance(const SunLight& light) {
  std::array<glm::dvec3, 6> limb = light.limb_darkening;
  return light.radiance * glsl::ocean_disc_limb_darkening(limb.data());
}

glm::dvec3 sky_irradiance(const sky::CookedSky& sky) { return sky::sky_sh9(sky, 0.0).up_irradiance; }

}  // namespace morgana::ocean
