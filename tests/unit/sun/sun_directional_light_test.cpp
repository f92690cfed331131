// The sun as a directional light against the sun pass's CPU reference (sun_image_rgb).
#include <gtest/gtest.h>

#include <cmath>

#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/sun/sun_directional_light.hpp"
#include "morgana/sun/sun_extent.hpp"
#include "morgana/sun/sun_reference.hpp"

namespace {

using namespace morgana;
constexpr double kDeg = M_PI / 180.0, kAzimuth = 250.0 * kDeg;

const atmosphere::RefractionTable& standard_table() {
  static const atmosphere::RefractionTable table = [] {
    atmosphere::TableSettings s;
    s.observer_height_m = 10.0;
    return atmosphere::build_refraction_table(atmosphere::builtin_profile("standard"), s);
  }();
  return table;
}

// Per channel, relative to the brightest channel of b (a low sun's blue is clipped to ~0: out of gamut).
double relative(const glm::dvec3& a, const glm::dvec3& b) {
  double worst = 0;
  const double scale = std::max({b.r, b.g, b.b});
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[c] - b[c]) / scale);
  return worst;
}

// The light's direction is the pixel whose green-band ray reaches the disc centre, and its radiance the sun pass's
// CPU reference there. The brightest pixel on the sun's vertical lies a few arcseconds higher (the lower part of
// the disc sees more air) and is at most 0.3% brighter than the centre.
TEST(SunDirectionalLight, RadianceIsTheSunPassDiscCentre) {
  const auto& table = standard_table();
  const auto bands = sun::sun_bands(table.bands_nm, 3.0);
  const std::size_t green = table.green_band();
  for (const double elevation_deg : {30.0, 5.0, 0.5, -0.3}) {
    const double e = elevation_deg * kDeg;
    const sun::SunDirectionalLight light = sun::sun_directional_light(table, bands, e, kAzimuth);
    ASSERT_TRUE(light.visible) << elevation_deg;
    EXPECT_NEAR(table.lookup(green, light.apparent_elevation).true_altitude, e, 1e-9) << elevation_deg;
    const glm::dvec3 pixel = sun::sun_image_rgb(table, bands, light.apparent_elevation, kAzimuth, e, kAzimuth, 1e-9);
    EXPECT_LT(relative(light.radiance, pixel), 1e-12) << elevation_deg;
    const double step = 0.5 / 3600.0 * kDeg, half_radius = 0.5 * sky::kSolarRadius;
    if (elevation_deg >= 30) {  // limb darkening rules: the brightest pixel is the centre's, within arcseconds
      double best_altitude = 0;
      glm::dvec3 best(0.0);
      for (double a = light.apparent_elevation - 30 * step; a <= light.apparent_elevation + 30 * step; a += step) {
        const glm::dvec3 l = sun::sun_image_rgb(table, bands, a, kAzimuth, e, kAzimuth, 1e-9);
        if (l.r > best.r) best = l, best_altitude = a;
      }
      const double below_peak = (best.r - light.radiance.r) / best.r;
      std::printf("sun %4.1f deg: radiance (%.5g %.5g %.5g), the brightest pixel %+.1f arcsec higher, %.1e brighter\n",
                  elevation_deg, light.radiance.r, light.radiance.g, light.radiance.b,
                  (best_altitude - light.apparent_elevation) / kDeg * 3600, below_peak);
      EXPECT_GE(below_peak, 0.0);
      EXPECT_LT(below_peak, 1e-5);
      EXPECT_NEAR(best_altitude, light.apparent_elevation, 4 / 3600.0 * kDeg);
    } else if (elevation_deg <= 1) {  // extinction rules: the disc brightens upwards through its centre (the lower
      // part sees more air)
      const auto at = [&](double a) { return sun::sun_image_rgb(table, bands, a, kAzimuth, e, kAzimuth, 1e-9).r; };
      EXPECT_LT(at(light.apparent_elevation - half_radius), light.radiance.r) << elevation_deg;
      EXPECT_GT(at(light.apparent_elevation + half_radius), light.radiance.r) << elevation_deg;
      std::printf("sun %4.1f deg: radiance (%.5g %.5g %.5g), red x %.3f half a radius higher\n", elevation_deg,
                  light.radiance.r, light.radiance.g, light.radiance.b,
                  at(light.apparent_elevation + half_radius) / light.radiance.r);
    }
    EXPECT_NEAR(light.direction.z, std::sin(light.apparent_elevation), 1e-12);
    EXPECT_GT(light.apparent_elevation, e);  // refraction lifts the sun
  }
}

// E = the disc's mean limb darkening x centre radiance x solid angle for a high sun (air mass constant over the
// disc): the mean of limb_b(mu) over the projected disc is the integral of limb_b(mu) 2 mu dmu.
TEST(SunDirectionalLight, IrradianceIsTheLimbDarkenedDisc) {
  const auto& table = standard_table();
  const auto bands = sun::sun_bands(table.bands_nm, 3.0);
  const double e = 30 * kDeg;
  const sun::SunDirectionalLight light = sun::sun_directional_light(table, bands, e, kAzimuth, 128);
  glm::dvec3 expected(0.0);
  for (const sun::SunBand& b : bands) {
    const double air_mass = table.lookup(b.table_row, light.apparent_elevation).air_mass;
    double mean = 0;
    constexpr int n = 2000;
    for (int i = 0; i < n; ++i) {
      const double mu = (i + 0.5) / n;
      mean += b.radiance(air_mass, mu) * 2 * mu / n;
    }
    expected += b.rgb_weight * mean;
  }
  expected *= light.solid_angle;
  const double error = relative(light.irradiance, expected);
  std::printf("sun 30 deg: irradiance / (radiance x solid angle) = %.4f (green), vs limb-darkened disc %.2e\n",
              light.irradiance.g / (light.radiance.g * light.solid_angle), error);
  EXPECT_LT(error, 3e-3);
  EXPECT_NEAR(light.solid_angle, M_PI * sky::kSolarRadius * sky::kSolarRadius, 2e-6 * light.solid_angle);
}

// The quadrature converges, and a flattened, setting sun gives less than its disc's radiance x solid angle.
TEST(SunDirectionalLight, IrradianceConvergesAndFollowsTheImage) {
  const auto& table = standard_table();
  const auto bands = sun::sun_bands(table.bands_nm, 3.0);
  double previous_ratio = 1.0;
  for (const double elevation_deg : {30.0, 0.0, -0.45, -0.6}) {
    const double e = elevation_deg * kDeg;
    const auto coarse = sun::sun_directional_light(table, bands, e, kAzimuth);
    const auto fine = sun::sun_directional_light(table, bands, e, kAzimuth, 4 * sun::kSunIrradianceCells);
    ASSERT_TRUE(coarse.visible);
    const double error = relative(coarse.irradiance, fine.irradiance);
    const double ratio = fine.irradiance.g / (fine.radiance.g * fine.solid_angle);
    std::printf("sun %5.2f deg: %d cells vs %d: %.2e; E / (L Omega) = %.3f\n", elevation_deg, sun::kSunIrradianceCells,
                4 * sun::kSunIrradianceCells, error, ratio);
    EXPECT_LT(error, 2e-3) << elevation_deg;
    // The frame's box (SunPass::apparent_extent: a margin of 2 px + 1e-4 rad) gives the same light, within the
    // coarser cells' error (the box is wider).
    const sun::ApparentBox frame_box = sun::apparent_box(table, bands, e, kAzimuth, sky::kSolarRadius, 2e-4);
    const auto framed = sun::sun_directional_light(table, bands, e, kAzimuth, frame_box);
    EXPECT_LT(relative(framed.irradiance, fine.irradiance), 5e-3) << elevation_deg;
    EXPECT_EQ(framed.radiance, coarse.radiance);
    if (fine.radiance.g > 0) {
      EXPECT_LT(ratio, previous_ratio) << elevation_deg;  // more flattened, then partly set
      previous_ratio = ratio;
    }
  }
}

TEST(SunDirectionalLight, BelowTheSeaHorizonGivesNoLight) {
  const auto& table = standard_table();
  const auto bands = sun::sun_bands(table.bands_nm, 3.0);
  const auto light = sun::sun_directional_light(table, bands, -2.0 * kDeg, kAzimuth);
  EXPECT_FALSE(light.visible);
  EXPECT_EQ(light.radiance, glm::dvec3(0.0));
  EXPECT_EQ(light.irradiance, glm::dvec3(0.0));
  EXPECT_GT(light.apparent_elevation, -2.0 * kDeg);
  EXPECT_THROW(sun::sun_directional_light(table, bands, 2.0, kAzimuth), InputError);
  EXPECT_THROW(sun::sun_directional_light(table, bands, 0.1, kAzimuth, 0), InputError);
}

}  // namespace
