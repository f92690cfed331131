#pragma once
// The sky's radiance as order-2 real spherical harmonics (9 RGB coefficients) and the irradiance they give
// ([Ramamoorthi & Hanrahan 2001]; docs/design.md §6.6): what a host lights its diffuse objects with.
// World frame: x east, y north, z up (direction_from_angles). Basis order (l, m): (0,0), (1,-1), (1,0), (1,1),
// (2,-2), (2,-1), (2,0), (2,1), (2,2), i.e. 1, y, z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2 times their constants.
#include <array>
#include <glm/vec3.hpp>

#include "morgana/engine/export.hpp"
#include "morgana/sky/hosek_wilkie.hpp"

namespace morgana::sky {

struct Sh9 {
  std::array<glm::dvec3, 9> coefficients{};  // L_lm, radiance units (the sky model's RGB)
};

// The real SH basis Y_lm at a unit direction.
MORGANA_API std::array<double, 9> sh9_basis(const glm::dvec3& direction);

// The radiance the 9 coefficients stand for along a unit direction (sum L_lm Y_lm).
MORGANA_API glm::dvec3 sh9_radiance(const Sh9& sh, const glm::dvec3& direction);

// Irradiance on a surface of unit normal n, E(n) = sum_l A_l sum_m L_lm Y_lm(n) with the clamped cosine's
// coefficients A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4 ([Ramamoorthi & Hanrahan 2001] eqs. 8, 9). Radiance units
// x sr.
MORGANA_API glm::dvec3 sh9_irradiance(const Sh9& sh, const glm::dvec3& normal);

// Quadrature of the sky projection: Gauss-Legendre in cos(theta) over the upper hemisphere x the midpoint rule
// in azimuth over [0, pi], mirrored (the sky is symmetric about the sun's vertical: each evaluation serves two
// directions). The defaults hold the irradiance within 0.2% of a 64 x 256 rule (tests/unit/sky/sky_sh9_test.cpp).
inline constexpr int kSh9ZenithNodes = 12;
inline constexpr int kSh9AzimuthNodes = 24;  // over [0, pi]

// What the lower hemisphere holds. Without the sea: 0. With it: the uniform radiance L_sea = E_sea / pi that
// gives a surface facing down the irradiance E_sea of a flat sea lit as the ocean pass lights it (eqs. 3.15-3.18
// at zero slope variance): the sky mirrored with the sea's Fresnel reflectance F (ocean_mean_fresnel at sigma 0:
// Schlick, R0 = 0.02) plus the water body, (1 - F) water_reflectance E_up / pi. Uniform on purpose: a hemisphere
// of constant radiance has SH terms l = 0 and odd l only, and the clamped cosine's odd l >= 3 terms vanish, so
// its irradiance is exact in SH9 for every normal; the sea's own structure (the sky's bright horizon mirrored)
// would add truncation error larger than the sea's light. No sun glitter (the host's sun light is direct light).
struct Sh9Below {
  bool sea = false;
  glm::dvec3 water_reflectance{0.0};  // [0, 1] per channel (ocean::SurfaceFrame::sea_colour)
};

struct SkySh9 {
  Sh9 radiance;
  glm::dvec3 up_irradiance{0.0};   // the sky's irradiance on a horizontal surface facing up, integral of L cos(theta)
                                   // over the upper hemisphere (the same quadrature, no SH truncation)
  glm::dvec3 sea_radiance{0.0};    // the lower hemisphere's uniform radiance (0 without the sea)
};

// The SH9 of the cooked sky (sky_rgb: the Hosek-Wilkie sky without the sun's disc) over the upper hemisphere,
// the lower hemisphere as `below` says. sun_azimuth: rad, clockwise from north. zenith_nodes in [1, 256],
// azimuth_nodes in [1, 1024]; InputError outside, or for a water reflectance outside [0, 1].
MORGANA_API SkySh9 sky_sh9(const CookedSky& sky, double sun_azimuth, const Sh9Below& below = {},
                           int zenith_nodes = kSh9ZenithNodes, int azimuth_nodes = kSh9AzimuthNodes);

}  // namespace morgana::sky
