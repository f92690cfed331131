#pragma once
// The Hosek-Wilkie 2013 solar radiance (spectral only), with limb darkening, in double precision.
#include <array>

#include "morgana/engine/export.hpp"
#include "morgana/sky/hosek_wilkie.hpp"

namespace morgana::sky {

// Angular radius of the solar disc used by the authors' model: 0.255°.
inline constexpr double kSolarRadius = 0.255 * 3.14159265358979323846 / 180.0;

// Spectral radiance (W m^-2 sr^-1 nm^-1) of the solar disc in `band` seen along a view ray at elevation
// view_elevation (radians; the fit covers [0, pi/2]; a ray below the horizon gets the horizon's value) and
// gamma radians from the disc centre: the attenuated disc-centre radiance times the limb darkening. Zero outside
// the disc (gamma > kSolarRadius), where the authors' code leaks a faint sun. Throws InputError for turbidity
// outside [1, 10], a band outside [0, 10], view_elevation outside [-pi/2, pi/2] or gamma outside [0, pi].
MORGANA_API double solar_radiance(double turbidity, int band, double view_elevation, double gamma);
MORGANA_API Spectrum solar_spectrum(double turbidity, double view_elevation, double gamma);

// The limb darkening of `band` (0..10) as the model writes it: radiance / disc-centre radiance = sum_i c_i mu^i,
// i = 0..5, mu the cosine on the solar surface (solar_disc_mu in shaders/common/hosek_wilkie_sun.glsl).
MORGANA_API std::array<double, 6> solar_limb_coefficients(int band);

}  // namespace morgana::sky
