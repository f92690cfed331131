// The sun's per-band model, extent and green flash on the CPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/glsl_cpp.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/colour.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/sun/green_flash.hpp"
#include "morgana/sun/sun_bands.hpp"
#include "morgana/sun/sun_extent.hpp"
#include "morgana/sun/sun_reference.hpp"

namespace {

using namespace morgana;
constexpr double kDeg = M_PI / 180.0, kArcsec = kDeg / 3600.0;

double kasten_young(double e) { return 1.0 / (std::sin(e) + 0.50572 * std::pow(e / kDeg + 6.07995, -1.6364)); }

const atmosphere::RefractionTable& table(const std::string& profile) {
  static std::map<std::string, atmosphere::RefractionTable> tables;
  if (!tables.count(profile)) {
    atmosphere::TableSettings s;
    s.observer_height_m = atmosphere::builtin_profile(profile).default_observer_height_m;
    tables[profile] = atmosphere::build_refraction_table(atmosphere::builtin_profile(profile), s);
  }
  return tables[profile];
}

// Beer-Lambert with the model's own optical depth reproduces the Hosek-Wilkie 2013 solar radiance where its
// straight-path air mass is right (above a few degrees), and the limb darkening is recovered exactly.
TEST(SunBands, ReproduceHosekWilkieSolarRadiance) {
  const std::vector<sun::SunBand> bands = sun::sun_bands(atmosphere::default_bands_nm(), 3.0);
  ASSERT_EQ(bands.size(), 8u);  // 400..680 step 40; the sRGB representatives carry no weight
  for (const sun::SunBand& b : bands) {
    const int k = int(std::lround((b.wavelength_nm - 320.0) / 40.0));
    // 90..10 deg: within 1.5% (the worst: 400 nm at 20 deg, 1.2%). At 5 deg the model's own optical depth has
    // begun to fall (its fit knows no refraction and a different low-sun geometry): ours is up to 12% darker at
    // 400 nm, 2% at 560 nm.
    for (double e_deg : {90.0, 60.0, 30.0, 20.0, 10.0, 5.0}) {
      const double e = e_deg * kDeg;
      const double model = sky::solar_radiance(3.0, k, e, 0.0);
      EXPECT_NEAR(b.radiance(kasten_young(e), 1.0), model, (e_deg >= 10.0 ? 0.015 : 0.13) * model)
          << b.wavelength_nm << " nm at " << e_deg;
    }
    for (double g : {0.1, 0.2, 0.25}) {
      const double gamma = g * kDeg, mu = std::sqrt(std::max(0.0, 1.0 - std::pow(std::sin(gamma) / std::sin(sky::kSolarRadius), 2)));
      EXPECT_NEAR(b.radiance(1.0, mu) / b.radiance(1.0, 1.0),
                  sky::solar_radiance(3.0, k, M_PI / 2, gamma) / sky::solar_radiance(3.0, k, M_PI / 2, 0.0), 1e-9);
    }
  }
}

// A white (flat) spectrum through the band weights gives the same colour as the sky module's integration.
TEST(SunBands, WeightsIntegrateLikeTheSkyModule) {
  const std::vector<sun::SunBand> bands = sun::sun_bands(atmosphere::default_bands_nm(), 3.0);
  glm::dvec3 rgb(0.0);
  for (const sun::SunBand& b : bands) rgb += b.rgb_weight;
  sky::Spectrum flat;
  flat.fill(1.0);
  const glm::dvec3 expected = sky::spectrum_to_linear_srgb(flat);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], expected[c], 1e-9 * std::abs(expected[c]));
  EXPECT_THROW(sun::sun_bands({550.0}, 11.0), InputError);
}

TEST(SunExtent, EmptyBelowTheSeaHorizonAndTightAboveIt) {
  const auto& t = table("standard");
  const auto bands = sun::sun_bands(t.bands_nm, 3.0);
  EXPECT_TRUE(sun::apparent_box(t, bands, -2.0 * kDeg, 0.0, sky::kSolarRadius, 1e-4).empty);
  const sun::ApparentBox high = sun::apparent_box(t, bands, 30.0 * kDeg, 1.0, sky::kSolarRadius, 1e-4);
  ASSERT_FALSE(high.empty);
  EXPECT_NEAR(high.altitude_hi - high.altitude_lo, 2.0 * (sky::kSolarRadius + 1e-4), 0.02 * kDeg);  // dispersion
  EXPECT_NEAR(high.azimuth_half_width, std::asin(std::sin(sky::kSolarRadius + 1e-4) / std::cos(high.altitude_hi)), 1e-9);
  Camera camera;
  camera.yaw = 1.0, camera.pitch = 30.0 * kDeg, camera.fov_y = 10.0 * kDeg, camera.aspect = 1.0;
  const sun::ScreenRect r = sun::screen_rect(camera.gpu(), high);
  EXPECT_LT(r.u0, 0.5);
  EXPECT_GT(r.u1, 0.5);
  EXPECT_NEAR(r.v1 - r.v0, 0.52 / 10.0, 0.01);  // ~ the disc's diameter over the field of view
  // Behind the eye, or across its plane but outside a wide view: nothing to draw.
  camera.yaw = 1.0 + M_PI;
  EXPECT_TRUE(sun::screen_rect(camera.gpu(), high).empty());
  camera.yaw = 1.0 + 0.5 * M_PI, camera.pitch = 0.0, camera.fov_y = 120.0 * kDeg;
  sun::ApparentBox across = high;  // 90 deg to the view's left, reaching 52 deg round, across the eye's plane
  across.azimuth_half_width = 0.9;
  across.altitude_lo = 75.0 * kDeg, across.altitude_hi = 80.0 * kDeg;  // above the view's highest corner (68 deg)
  EXPECT_TRUE(sun::screen_rect(camera.gpu(), across).empty());
  across.altitude_lo = 0.0, across.altitude_hi = 30.0 * kDeg;  // within the view's elevations: the whole screen
  const sun::ScreenRect whole = sun::screen_rect(camera.gpu(), across);
  EXPECT_EQ(whole.u0, 0.0);
  EXPECT_EQ(whole.v1, 1.0);
}

TEST(SunReference, OmegaHasTwoImagesInOneColumn) {
  // thesis-inferior, observer 5 m, sun just below the horizon: scanning up the sun's vertical, the disc is seen
  // in two separate apparent ranges (the sun and its inverted image) or one joined omega.
  const auto& t = table("thesis-inferior");
  const size_t green = 9;
  int runs = 0;
  bool inside = false;
  for (double a = -0.3 * kDeg; a < 0.6 * kDeg; a += 0.2 / 60.0 * kDeg) {
    const bool sees = sun::band_sees_disc(t, green, a, 0.0, -0.19 * kDeg, 0.0);
    runs += sees && !inside;
    inside = sees;
  }
  EXPECT_EQ(runs, 2);
}

// The disc is drawn from the 8 bands 40 nm apart that carry the colour (sun_bands); each stands for the wavelengths
// of its hat (40 nm either side), which a real atmosphere refracts each by its own amount. Where the bands image
// apart (the green-flash scene: the lens over an inferior mirage, one per band, the bluer larger) the picture must
// blend as those wavelengths do: the reference spreads each band's light over its hat in 6 nm steps, each step
// refracted by a 6 nm table (the band's emission and extinction kept, so only the refraction differs). Compared
// over 160 x 160 samples of the images' box, the mean |RGB| difference relative to the mean.
TEST(SunReference, TheBandsBlendLikeTheWavelengthsTheyStandFor) {
  const auto& coarse = table("thesis-inferior");
  atmosphere::TableSettings fine_settings = coarse.settings;
  fine_settings.bands_nm.clear();
  for (double nm = 360.0; nm <= 720.0; nm += 6.0) fine_settings.bands_nm.push_back(nm);
  const atmosphere::RefractionTable fine =
      atmosphere::build_refraction_table(atmosphere::builtin_profile("thesis-inferior"), fine_settings);
  const auto coarse_bands = sun::sun_bands(coarse.bands_nm, 2.0);
  std::vector<sun::SunBand> spread_bands;
  for (const sun::SunBand& band : coarse_bands) {
    const auto hat = [&](std::size_t row) { return std::max(0.0, 1.0 - std::abs(fine.bands_nm[row] - band.wavelength_nm) / 40.0); };
    double hat_sum = 0.0;
    for (std::size_t row = 0; row < fine.bands_nm.size(); ++row) hat_sum += hat(row);
    for (std::size_t row = 0; row < fine.bands_nm.size(); ++row) {
      if (hat(row) <= 0.0) continue;
      sun::SunBand part = band;
      part.table_row = row;
      part.wavelength_nm = fine.bands_nm[row];
      part.rgb_weight = band.rgb_weight * (hat(row) / hat_sum);
      spread_bands.push_back(part);
    }
  }
  std::stable_sort(spread_bands.begin(), spread_bands.end(),
                   [](const sun::SunBand& a, const sun::SunBand& b) { return a.wavelength_nm < b.wavelength_nm; });
  const double sun_elevation = -0.7253 * kDeg;
  const sun::ApparentBox box = sun::apparent_box(fine, spread_bands, sun_elevation, 0.0, sky::kSolarRadius, 1e-5);
  ASSERT_FALSE(box.empty);
  constexpr int kSamples = 160;
  const double pixel = (box.altitude_hi - box.altitude_lo) / kSamples;
  double difference = 0.0, total = 0.0;
  double sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0};
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < kSamples; ++j) {
      const double altitude = box.altitude_lo + (i + 0.5) * pixel;
      const double azimuth = box.azimuth - box.azimuth_half_width + (j + 0.5) * 2.0 * box.azimuth_half_width / kSamples;
      const glm::dvec3 a = sun::sun_image_rgb(coarse, coarse_bands, altitude, azimuth, sun_elevation, 0.0, pixel);
      const glm::dvec3 b = sun::sun_image_rgb(fine, spread_bands, altitude, azimuth, sun_elevation, 0.0, pixel);
      for (int c = 0; c < 3; ++c) difference += std::abs(a[c] - b[c]), total += b[c];
      for (int c = 0; c < 3; ++c) sa[c] += a[c], sb[c] += b[c];
    }
  std::printf("light of the 8 bands over their wavelengths' (R, G, B): %.3f %.3f %.3f\n", sa[0] / sb[0], sa[1] / sb[1],
              sa[2] / sb[2]);
  ASSERT_GT(total, 0.0);
  std::printf("8 bands against their wavelengths 6 nm apart: mean |RGB difference| %.4f of the mean\n",
              difference / total);
  // 0.134 (0.317 with hard band edges). What is left is mostly light the bands lose: a band whose own wavelength
  // has set under the mirage's vanishing line (a hard edge in the table's status, not the disc's) still has the
  // bluer side of its hat above it (here the 8 bands have 0.43 of the red, 0.88 of the green).
  EXPECT_LT(difference / total, 0.2);
}

// Measured from the tables (docs/design.md §7.4): the green-only sliver.
TEST(GreenFlash, StandardIsSecondsAndArcsecondsThesisInferiorMagnifies) {
  const sun::GreenFlash standard = sun::measure_green_flash(table("standard"), sky::kSolarRadius, 0.25);
  std::printf("standard: %.2f arcsec, %.2f s, sliver %.1f arcsec\n", standard.true_extent / kArcsec,
              standard.duration_s, standard.sliver_height / kArcsec);
  // The dispersion of refraction between 612 and 549 nm at the horizon is ~8-10" (Young 2006 gives ~10" at sea level).
  EXPECT_GT(standard.true_extent, 4.0 * kArcsec);
  EXPECT_LT(standard.true_extent, 15.0 * kArcsec);
  EXPECT_NEAR(standard.duration_s, standard.true_extent / (0.25 * kDeg / 60.0), 1e-9);
  const sun::GreenFlash inferior = sun::measure_green_flash(table("thesis-inferior"), sky::kSolarRadius, 0.25);
  std::printf("thesis-inferior: %.2f arcsec, %.2f s, sliver %.1f arcsec\n", inferior.true_extent / kArcsec,
              inferior.duration_s, inferior.sliver_height / kArcsec);
  EXPECT_GT(inferior.true_extent, 0.0);
  EXPECT_GT(inferior.sliver_height, 5.0 * standard.sliver_height);  // magnified at the mirage's vanishing line
  EXPECT_THROW(sun::measure_green_flash(table("standard"), sky::kSolarRadius, 0.0), InputError);
}

TEST(SkyLookup, PolynomialAcosMatchesTheTextureMap) {
  using namespace morgana::glsl;
  const glm::dvec2 sun_h(std::sin(4.0), std::cos(4.0));
  const glm::dvec3 sun(sun_h, 0.0);
  double worst = 0.0;
  for (double az = 0.0; az < 6.3; az += 0.37)
    for (double el = -0.1; el < 1.57; el += 0.013) {
      const glm::dvec3 d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
      const glm::dvec2 angles = sky_view_angles(d, sun);
      const glm::dvec2 exact = sky_texture_param(angles.x, angles.y), fast = sun_sky_param(d, sun_h);
      worst = std::max({worst, std::abs(exact.x - fast.x) * 255.0, std::abs(exact.y - fast.y) * 127.0});
    }
  EXPECT_LT(worst, 0.02);  // texels of the 256 x 128 sky texture
}

}  // namespace
