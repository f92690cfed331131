// Haze to a point: its limits (no air, endless air), the coefficients against published values, the ordering with
// turbidity, and the exponential atmosphere's closed form against a numerical integral.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/glsl_cpp.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/aerial_perspective.hpp"

namespace morgana::sky {
namespace {

constexpr double kPi = 3.14159265358979323846, kDegree = kPi / 180.0, kSunAzimuth = 250.0 * kDegree;

glm::dvec3 world(double azimuth, double elevation) {
  return {std::cos(elevation) * std::sin(azimuth), std::cos(elevation) * std::cos(azimuth), std::sin(elevation)};
}

TEST(AerialPerspective, NoAirNoHaze) {
  const CookedSky sky = cook(3.0, 0.1, 5 * kDegree);
  const Haze haze = haze_to_point(sky, kSunAzimuth, 10.0, world(0.3, 0.0), 0.0);
  EXPECT_EQ(haze.transmittance, glm::dvec3(1.0));
  EXPECT_EQ(haze.inscatter, glm::dvec3(0.0));
}

// An object at infinity is the sky: the horizon's for a level or downward ray, the sky along a rising one.
TEST(AerialPerspective, EndlessAirIsTheSky) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double turbidity : {1.0, 3.0, 10.0}) {
    const CookedSky sky = cook(turbidity, 0.1, 5 * kDegree);
    for (const double elevation_deg : {-10.0, 0.0, 10.0, 60.0}) {
      const glm::dvec3 d = world(kSunAzimuth + 1.0, elevation_deg * kDegree);
      const glm::dvec3 seen = sky_rgb(sky, std::acos(d.z), 1.0);
      const Haze far = haze_to_point(sky, kSunAzimuth, 10.0, d, inf);
      const Haze very_far = haze_to_point(sky, kSunAzimuth, 10.0, d, 1e9);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(far.inscatter[c], seen[c], 1e-12 * seen[c]) << turbidity << " " << elevation_deg;
        EXPECT_NEAR(very_far.inscatter[c], seen[c], 1e-9 * seen[c]) << turbidity << " " << elevation_deg;
        if (elevation_deg <= 0) EXPECT_EQ(far.transmittance[c], 0.0);
        else EXPECT_GT(far.transmittance[c], 0.0);  // the rest of the sky's light comes from beyond the air
      }
      if (elevation_deg <= 0) {  // the horizon's sky at that azimuth
        const glm::dvec3 horizon = sky_rgb(sky, kPi / 2, 1.0);
        EXPECT_NEAR(far.inscatter.g, horizon.g, 1e-12 * horizon.g);
      }
    }
  }
}

// Rayleigh at sea level against the values of [Bruneton & Neyret 2008] (5.8, 13.5, 33.1) x 1e-6 / m at
// (680, 550, 440) nm: within 1%; aerosol from turbidity 1 is none.
TEST(AerialPerspective, CoefficientsAgreeWithPublishedRayleigh) {
  const double published[3][2] = {{680, 5.8e-6}, {550, 13.5e-6}, {440, 33.1e-6}};
  for (const auto& [nm, beta] : published)
    EXPECT_NEAR(glsl::haze_rayleigh_coefficient(nm), beta, 0.01 * beta) << nm;
  EXPECT_EQ(glsl::haze_aerosol_coefficient(550.0, 1.0), 0.0);
  // Turbidity's definition: (tau_R + tau_M) / tau_R at 550 nm, vertical columns beta H.
  const double tau_r = glsl::haze_rayleigh_coefficient(550.0) * glsl::HAZE_RAYLEIGH_SCALE_HEIGHT_M;
  const double tau_m = glsl::haze_aerosol_coefficient(550.0, 4.0) * glsl::HAZE_AEROSOL_SCALE_HEIGHT_M;
  EXPECT_NEAR((tau_r + tau_m) / tau_r, 4.0, 1e-12);
  // Visibility (Koschmieder, 3.912 / beta at 550 nm): clear at turbidity 2, hazy at 10.
  const glm::dvec3 clear = sea_level_extinction(2.0), hazy = sea_level_extinction(10.0);
  std::printf("visibility: T 2 %.0f km, T 10 %.1f km\n", 3.912 / clear.g / 1e3, 3.912 / hazy.g / 1e3);
  EXPECT_GT(3.912 / clear.g, 20e3);
  EXPECT_LT(3.912 / hazy.g, 10e3);
  EXPECT_GT(clear.b, clear.r);  // blue is scattered more
}

TEST(AerialPerspective, HazierAirHidesMore) {
  const glm::dvec3 d = world(kSunAzimuth + 2.0, 0.0);
  for (const double distance : {100.0, 1e3, 1e4, 5e4}) {
    const Haze clear = haze_to_point(cook(1.0, 0.1, 5 * kDegree), kSunAzimuth, 10.0, d, distance);
    const Haze hazy = haze_to_point(cook(10.0, 0.1, 5 * kDegree), kSunAzimuth, 10.0, d, distance);
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT(hazy.transmittance[c], clear.transmittance[c]) << distance;
      EXPECT_GT(clear.transmittance[c], 0.0);
    }
    EXPECT_LT(clear.transmittance.b, clear.transmittance.r);  // distant objects turn blue in clear air
    const Haze nearer = haze_to_point(cook(1.0, 0.1, 5 * kDegree), kSunAzimuth, 10.0, d, 0.5 * distance);
    EXPECT_GT(nearer.transmittance.g, clear.transmittance.g);
    EXPECT_LT(nearer.inscatter.g, clear.inscatter.g);
  }
}

// The closed form of the exponential atmosphere along a sloping ray against the midpoint rule.
TEST(AerialPerspective, EquivalentLengthIsTheIntegralOfDensity) {
  for (const double s : {-0.05, -1e-5, 0.0, 1e-5, 0.2, 1.0})
    for (const double d : {10.0, 3e3, 2e4}) {
      constexpr int n = 20000;
      const double h0 = 15.0, scale = glsl::HAZE_AEROSOL_SCALE_HEIGHT_M;
      double integral = 0;
      for (int i = 0; i < n; ++i) integral += std::exp(-(h0 + s * (i + 0.5) * d / n) / scale) * d / n;
      EXPECT_NEAR(glsl::haze_equivalent_length(h0, s, d, scale), integral, 1e-6 * integral) << s << " " << d;
    }
}

TEST(AerialPerspective, RejectsBadInput) {
  const CookedSky sky = cook(3.0, 0.1, 0.1);
  EXPECT_THROW(haze_to_point(sky, 0.0, 10.0, {0, 1, 0}, -1.0), InputError);
  EXPECT_THROW(haze_to_point(sky, 0.0, 10.0, {0, 1, 0}, std::nan("")), InputError);
  EXPECT_THROW(haze_to_point(sky, 0.0, -1.0, {0, 1, 0}, 10.0), InputError);
  EXPECT_THROW(haze_to_point(sky, 0.0, 10.0, {0, 0, 0}, 10.0), InputError);
  EXPECT_THROW(sea_level_extinction(11.0), InputError);
}

}  // namespace
}  // namespace morgana::sky
