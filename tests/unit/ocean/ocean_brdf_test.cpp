// The sea's BRDF formulas (shaders/common/ocean_brdf.glsl, compiled here in double): energy, the sun term against
// brute-force integration over the slope distribution at sunset zenith angles, and one test per Bruneton 2010
// reference-code bug that morgana fixes (docs/design.md §9.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "common/glsl_cpp.hpp"
#include "morgana/sky/hosek_wilkie.hpp"
#include "morgana/sky/solar.hpp"

namespace morgana::ocean {
namespace {

using glm::dvec2;
using glm::dvec3;
constexpr double kPi = 3.14159265358979323846, kDegree = kPi / 180.0;
constexpr double kSunRadius = 0.255 * kDegree;

// Smith's Lambda for Gaussian slopes in double with the library erfc, given the variance along the azimuth.
double reference_lambda(double cos_theta, double variance_along) {
  const double nu = cos_theta / std::sqrt((1 - cos_theta * cos_theta) * 2 * variance_along);
  return 0.5 * (std::exp(-nu * nu) / (nu * std::sqrt(kPi)) - std::erfc(nu));
}

// A direction in the tangent frame (u along the wind) from its zenith angle and azimuth from the wind.
dvec3 direction(double zenith, double azimuth) {
  return {std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth), std::cos(zenith)};
}

TEST(OceanBrdf, ErfcIsAccurateEverywhere) {
  double worst = 0;
  for (double x = -3; x <= 9; x += 0.01) {
    const double relative = std::abs(glsl::ocean_erfc(x) / std::erfc(x) - 1);
    worst = std::max(worst, relative);
  }
  std::printf("  erfc worst relative error on [-3, 9]: %.3g\n", worst);
  EXPECT_LT(worst, 1.3e-7);  // Numerical Recipes' bound: 1.2e-7
}

// Bruneton 2010's fast erfc, kept here only to show the test would catch it.
double fast_erfc(double x) { return 2.0 * std::exp(-x * x) / (2.319 * x + std::sqrt(4.0 + 1.52 * x * x)); }

TEST(OceanBrdf, SmithLambdaIsAccurateAtSunsetZenithAngles) {
  // Fix 1: Lambda from the accurate (scaled) erfc matches the library within 1e-5 at 80-89 degrees, calm seas
  // included. With the reference code's fast erfc the difference of two nearly equal terms is 1.5-2.6x too large
  // at 80-85 degrees for the small variances of a calm or well-resolved sea.
  double fast_worst = 0;
  for (double variance : {2e-5, 1e-4, 1e-3, 0.004, 0.03, 0.08}) {
    double worst = 0;
    for (double zenith_deg = 80; zenith_deg <= 89; zenith_deg += 0.5) {
      const double cos_theta = std::cos(zenith_deg * kDegree);
      const double want = reference_lambda(cos_theta, variance);
      const double got = glsl::ocean_smith_lambda(direction(zenith_deg * kDegree, 0), dvec2(variance, 0.5 * variance));
      const double nu = cos_theta / std::sqrt((1 - cos_theta * cos_theta) * 2 * variance);
      const double fast = 0.5 * (std::exp(-nu * nu) / (nu * std::sqrt(kPi)) - fast_erfc(nu));
      if (zenith_deg <= 85 && want > 0) fast_worst = std::max(fast_worst, fast / want);
      if (want < 1e-30) {  // 1 + Lambda = 1 in any precision
        EXPECT_LT(got, 1e-30);
        continue;
      }
      worst = std::max(worst, std::abs(got / want - 1));
    }
    std::printf("  sigma^2 %.0e: Lambda rel error %.2g at 80-89 deg\n", variance, worst);
    EXPECT_LT(worst, 1e-5) << variance;
  }
  std::printf("  the fast erfc's Lambda at 80-85 deg: up to %.2fx the true value\n", fast_worst);
  EXPECT_GT(fast_worst, 1.4) << "the reference bug should be visible in this range";
}

TEST(OceanBrdf, ViewAzimuthVarianceUsesCosSquaredOfTheAzimuth) {
  // Fix 2: sigma_v^2 = sigma_u^2 cos^2(phi) + sigma_c^2 sin^2(phi), phi the azimuth from the wind.
  const dvec2 sigma_sq(0.02, 0.008);
  for (double phi_deg : {0.0, 30.0, 60.0, 90.0, 135.0}) {
    const double phi = phi_deg * kDegree, zenith = 84 * kDegree;
    const double along = sigma_sq.x * std::cos(phi) * std::cos(phi) + sigma_sq.y * std::sin(phi) * std::sin(phi);
    EXPECT_NEAR(glsl::ocean_variance_along(direction(zenith, phi), sigma_sq), along, 1e-15) << phi_deg;
    EXPECT_NEAR(glsl::ocean_smith_lambda(direction(zenith, phi), sigma_sq) / reference_lambda(std::cos(zenith), along),
                1.0, 1e-5) << phi_deg;
    if (phi_deg == 60.0) {  // the reference code's cos^2 = 1 / (1 + phi^2), phi in radians: 0.48 instead of 0.25
      const double wrong = sigma_sq.x / (1 + phi * phi) + sigma_sq.y * (1 - 1 / (1 + phi * phi));
      EXPECT_GT(std::abs(wrong / along - 1), 0.1);
    }
  }
}

TEST(OceanBrdf, YawedFootprintIsTheUnyawedOneRotated) {
  // Fix 3: J's columns are the world derivatives of the sea point along screen x and y. Yawing the camera by psi
  // rotates them; the footprint along a direction rotated with it must not change (J J^T). J^T J would.
  const dvec2 d_dx(0.8, 0.1), d_dy(0.3, 6.0);  // a grazing view: long along the view
  const dvec2 wind(std::cos(0.4), std::sin(0.4));
  auto rotate = [](dvec2 p, double a) { return dvec2(std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y); };
  auto jtj_length = [](dvec2 a, dvec2 b, dvec2 d) {  // the reference code's J^T J as a world quadratic form
    const double m00 = glm::dot(a, a), m01 = glm::dot(a, b), m11 = glm::dot(b, b);
    return std::sqrt(d.x * d.x * m00 + 2 * d.x * d.y * m01 + d.y * d.y * m11);
  };
  const double unyawed = glsl::ocean_footprint_length(d_dx, d_dy, wind);
  for (double yaw_deg : {10.0, 45.0, 90.0, 160.0}) {
    const double psi = yaw_deg * kDegree;
    const double yawed = glsl::ocean_footprint_length(rotate(d_dx, psi), rotate(d_dy, psi), rotate(wind, psi));
    EXPECT_NEAR(yawed, unyawed, 1e-12 * unyawed) << yaw_deg;
    const double wrong = jtj_length(rotate(d_dx, psi), rotate(d_dy, psi), rotate(wind, psi));
    EXPECT_GT(std::abs(wrong - jtj_length(d_dx, d_dy, wind)), 0.01 * unyawed) << "J^T J is not yaw-invariant";
  }
  // And it is the footprint: along the screen-x derivative's own direction it is at least |d_dx|.
  EXPECT_GE(glsl::ocean_footprint_length(d_dx, d_dy, glm::normalize(d_dx)), glm::length(d_dx));
}

TEST(OceanBrdf, LargeFootprintsMoveEverySlopeIntoTheBrdf) {
  // Fix 4: no clamp: as the footprint grows, the filter weight falls to 0 and the BRDF variance reaches the total.
  const double resolved[3] = {0.004, 0.006, 0.003}, unresolved = 0.002, wavelength[3] = {30, 6, 1.1};
  double previous = 0;
  for (double footprint : {0.01, 1.0, 10.0, 100.0, 1e4, 1e7}) {
    double variance = unresolved;
    for (int c = 0; c < 3; ++c)
      variance += glsl::ocean_filtered_variance(resolved[c], glsl::ocean_filter_weight(wavelength[c], footprint));
    EXPECT_GE(variance, previous - 1e-15);
    previous = variance;
  }
  EXPECT_DOUBLE_EQ(previous, unresolved + 0.004 + 0.006 + 0.003);
  EXPECT_EQ(glsl::ocean_filter_weight(1.0, 1e7), 0.0);
  EXPECT_EQ(glsl::ocean_filter_weight(30.0, 1.0), 1.0);
}

// Integral of ocean_sun_reflectance over the light's hemisphere, by the change of variables l = reflect(-v, h(zeta)),
// d(omega_l) = 4 (v.h) h_z^3 d(zeta), on a grid of slopes over +-8 sigma.
double directional_albedo(const dvec3& v, const dvec2& sigma_sq) {
  const int n = 800;
  const dvec2 range = 8.0 * glm::sqrt(sigma_sq);
  const dvec2 step = 2.0 * range / double(n);
  double total = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const dvec2 zeta = -range + (dvec2(i, j) + 0.5) * step;
      const dvec3 h = glm::normalize(dvec3(-zeta.x, -zeta.y, 1.0));
      const double vh = glm::dot(v, h);
      if (vh <= 0) continue;
      const dvec3 l = 2.0 * vh * h - v;
      total += glsl::ocean_sun_reflectance(v, l, sigma_sq) * 4 * vh * h.z * h.z * h.z * step.x * step.y;
    }
  return total;
}

TEST(OceanBrdf, ConservesEnergy) {
  for (const dvec2 sigma_sq : {dvec2(2e-5, 2e-5), dvec2(0.004, 0.003), dvec2(0.02, 0.012), dvec2(0.1, 0.06)})
    for (double zenith_deg : {0.0, 40.0, 70.0, 80.0, 85.0, 88.0, 89.5}) {
      const double albedo = directional_albedo(direction(zenith_deg * kDegree, 0.7), sigma_sq);
      std::printf("  sigma^2 (%.0e, %.0e) view zenith %4.1f: directional albedo %.4f\n", sigma_sq.x, sigma_sq.y,
                  zenith_deg, albedo);
      EXPECT_LE(albedo, 1.0);
      EXPECT_GT(albedo, 0.015);  // at least about R0 (less where the lobe leaves the hemisphere)
    }
}

// The sun's reflection by brute force: the fraction of the visible slopes whose mirror direction falls in the
// sun's disc, weighted by Fresnel and the height-correlated Smith shadowing with the library erfc (eq. 3.13), and
// by the disc's limb darkening sum_i limb[i] mu^i where given.
double brute_force_sun(const dvec3& v, const dvec3& sun, const dvec2& sigma_sq, const double* limb = nullptr) {
  auto slope_of = [&](const dvec3& l) { const dvec3 h = v + l; return dvec2(-h.x / h.z, -h.y / h.z); };
  auto lambda = [&](const dvec3& d) {
    const double horizontal = d.x * d.x + d.y * d.y;
    return reference_lambda(d.z, (d.x * d.x * sigma_sq.x + d.y * d.y * sigma_sq.y) / horizontal);
  };
  // Bounding box of the disc's pre-image in slope space.
  const dvec3 e1 = glm::normalize(glm::cross(sun, dvec3(0, 0, 1))), e2 = glm::cross(e1, sun);
  dvec2 lo(1e9), hi(-1e9);
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * kPi * k / 64;
    const dvec3 edge = glm::normalize(sun + std::tan(kSunRadius) * (std::cos(a) * e1 + std::sin(a) * e2));
    lo = glm::min(lo, slope_of(edge));
    hi = glm::max(hi, slope_of(edge));
  }
  const dvec2 margin = 0.1 * (hi - lo);
  lo -= margin;
  hi += margin;
  const int n = 1200;
  const dvec2 step = (hi - lo) / double(n);
  const double lambda_v = lambda(v), cos_radius = std::cos(kSunRadius);
  double total = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const dvec2 zeta = lo + (dvec2(i, j) + 0.5) * step;
      const dvec3 f = glm::normalize(dvec3(-zeta.x, -zeta.y, 1.0));
      const double vf = glm::dot(v, f);
      if (vf <= 0) continue;
      const dvec3 r = 2.0 * vf * f - v;
      const double cos_gamma = glm::dot(r, sun);
      if (cos_gamma < cos_radius) continue;
      double darkening = 1.0;
      if (limb) {
        const double s = std::sqrt(std::max(1.0 - cos_gamma * cos_gamma, 0.0)) / std::sin(kSunRadius);
        const double mu = std::sqrt(std::max(1.0 - s * s, 0.0));
        darkening = 0.0;
        for (int k = 5; k >= 0; --k) darkening = darkening * mu + limb[k];
      }
      const double pdf = std::exp(-0.5 * (zeta.x * zeta.x / sigma_sq.x + zeta.y * zeta.y / sigma_sq.y)) /
                         (2 * kPi * std::sqrt(sigma_sq.x * sigma_sq.y));
      const double fresnel = 0.02 + 0.98 * std::pow(1 - vf, 5);
      total += darkening * pdf * vf / (f.z * v.z) * fresnel / (1 + lambda_v + lambda(r)) * step.x * step.y;
    }
  return total;
}

// The shader's sun term for an unrefracted disc: rows of the disc (ocean_image_tap, 4 as in the shader), each
// integrated over its azimuth extent and, where given, darkened by its mean limb darkening (one channel's
// coefficients), times the Fresnel-shadowing factor at the centre. Tangent frame = world.
double shader_sun(const dvec3& v, const dvec3& sun, const dvec2& sigma_sq, int taps, const double* limb = nullptr) {
  const double sun_altitude = std::asin(sun.z);
  const dvec2 sun_horizontal = glm::normalize(dvec2(sun.x, sun.y));
  const glm::dmat3 identity(1.0);
  double rows = 0;
  for (int k = 0; k < taps; ++k) {
    double altitude = 0, weight = 0;
    glsl::ocean_image_tap(k, taps, sun_altitude - kSunRadius, sun_altitude + kSunRadius, altitude, weight);
    dvec3 l, along_row;
    glsl::ocean_row_direction(altitude, sun_horizontal, identity, l, along_row);
    const double half_width = glsl::ocean_disc_row_half_width(altitude, sun_altitude, kSunRadius);
    double darkening = 1.0;
    if (limb) {
      dvec3 channel[6];
      for (int i = 0; i < 6; ++i) channel[i] = dvec3(limb[i]);
      darkening = glsl::ocean_row_limb_darkening(channel, glsl::ocean_facet_slope(v, l),
                                                 glsl::ocean_facet_slope_rate(v, l, along_row), sigma_sq, half_width,
                                                 half_width * std::cos(altitude) / kSunRadius).x;
    }
    rows += weight * darkening * glsl::ocean_sun_row(v, l, along_row, sigma_sq, half_width);
  }
  return glsl::ocean_sun_factor(v, sun, sigma_sq) * rows;
}

TEST(OceanBrdf, SunTermMatchesBruteForceAtSunsetZenithAngles) {
  const double solid_angle = 2 * kPi * (1 - std::cos(kSunRadius));
  const dvec2 sigma_sq(0.012, 0.007);
  double worst = 0, worst_point = 0;
  for (double sun_zenith_deg : {80.0, 83.0, 86.0, 88.0, 89.0})
    for (double view_elevation_deg : {3.0, 8.0, 20.0})
      for (double lobe_offset : {0.0, 1.0, 2.0}) {
        const dvec3 sun = direction(sun_zenith_deg * kDegree, 0.3);
        // The view looks towards the sun's azimuth, offset by 0, 1 or 2 slope standard deviations across.
        const double e_v = view_elevation_deg * kDegree, e_s = (90 - sun_zenith_deg) * kDegree;
        const double offset = lobe_offset * std::sqrt(sigma_sq.y) * (std::sin(e_v) + std::sin(e_s)) / std::cos(e_v);
        const dvec3 v = direction(kPi / 2 - e_v, 0.3 + kPi + offset);
        const double want = brute_force_sun(v, sun, sigma_sq);
        const double got = shader_sun(v, sun, sigma_sq, 4);
        const double point = glsl::ocean_sun_reflectance(v, sun, sigma_sq) * solid_angle;  // eq. 3.14 as it stands
        const double relative = std::abs(got / want - 1);
        worst = std::max(worst, relative);
        worst_point = std::max(worst_point, std::abs(point / want - 1));
        EXPECT_LT(relative, 0.02) << "sun zenith " << sun_zenith_deg << " view elevation " << view_elevation_deg
                                  << " lobe offset " << lobe_offset << ": " << got << " vs " << want;
      }
  std::printf("  sun term vs brute force, sun zenith 80-89 deg: worst relative difference %.3g "
              "(eq. 3.14 with a point sun: %.3g)\n", worst, worst_point);
}

// The glitter of a limb-darkened disc (the model's 560 nm band): each row's mean darkening in the shader's sum
// against the brute force darkening every reflected direction; calm and rough seas, the sun low and lower.
TEST(OceanBrdf, LimbDarkenedSunTermMatchesBruteForce) {
  const std::array<double, 6> limb = sky::solar_limb_coefficients(6);
  double worst = 0, darkening = 0;
  for (const dvec2 sigma_sq : {dvec2(0.012, 0.007), dvec2(2e-4, 1e-4)})
    for (double sun_zenith_deg : {83.0, 88.0})
      for (double view_elevation_deg : {3.0, 8.0}) {
        const dvec3 sun = direction(sun_zenith_deg * kDegree, 0.3);
        const dvec3 v = direction(kPi / 2 - view_elevation_deg * kDegree, 0.3 + kPi);
        const double want = brute_force_sun(v, sun, sigma_sq, limb.data());
        const double got = shader_sun(v, sun, sigma_sq, 4, limb.data());
        worst = std::max(worst, std::abs(got / want - 1));
        darkening = std::max(darkening, want / brute_force_sun(v, sun, sigma_sq));
        EXPECT_NEAR(got / want, 1.0, 0.02) << "sigma^2 " << sigma_sq.x << " sun zenith " << sun_zenith_deg
                                           << " view elevation " << view_elevation_deg;
      }
  EXPECT_LT(darkening, 0.9);  // the limb takes a real share of the glitter
  std::printf("  limb-darkened sun term vs brute force: worst relative difference %.3g (darkening <= %.3f)\n", worst,
              darkening);
}

// The sky a rough sea reflects, read across the slope lobe (ocean_sky_tap) against brute force over the slope
// Gaussian (each facet seen in proportion to its projected area, mirroring below the horizon onto the horizon), on
// the Hosek-Wilkie sky of a sun 4 deg up: views 3-30 deg down towards, across and away from the sun, slope
// variances from a calm sea's to a gale's. The mirror direction alone is up to 3.3x too bright (a grazing view of
// a rough sea towards the sun reads the bright horizon for every facet); `high`'s 4 taps come within 15% of the
// lobe's mean, `reference`'s 16 within 7% (2 taps: 40%).
TEST(OceanBrdf, SkyTapsHoldTheReflectedLobesMean) {
  const sky::CookedSky sky = sky::cook(3.0, 0.1, 4.0 * kDegree);  // the sun along +x
  const auto radiance = [&](const dvec3& r) {
    return sky::sky_rgb(sky, std::acos(std::clamp(r.z, 0.0, 1.0)), std::atan2(r.y, r.x)).g;
  };
  const auto taps_mean = [&](const dvec3& v, const dvec2& sigma_sq, int count) {
    double sum = 0, weights = 0;
    for (int k = 0; k < count; ++k) {
      dvec3 r;
      double weight = 0;
      glsl::ocean_sky_tap(k, count, v, sigma_sq, r, weight);
      sum += weight * radiance(r);
      weights += weight;
    }
    return sum / weights;
  };
  double worst[3] = {0, 0, 0};  // 1, 4, 16 taps
  for (const dvec2 sigma_sq : {dvec2(0.002, 0.001), dvec2(0.012, 0.007), dvec2(0.04, 0.03)})
    for (const double view_elevation_deg : {3.0, 10.0, 30.0})
      for (const double view_azimuth_deg : {180.0, 90.0, 0.0}) {  // towards the sun (v points back), side, away
        const dvec3 v = direction(kPi / 2 - view_elevation_deg * kDegree, view_azimuth_deg * kDegree);
        const int n = 400;
        const dvec2 sigma = glm::sqrt(sigma_sq);
        double sum = 0, total = 0;
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            const dvec2 zeta = dvec2(-5.0 + 10.0 * (i + 0.5) / n, -5.0 + 10.0 * (j + 0.5) / n) * sigma;
            const dvec3 m(-zeta.x, -zeta.y, 1.0);
            const double w = std::exp(-0.5 * (zeta.x * zeta.x / sigma_sq.x + zeta.y * zeta.y / sigma_sq.y)) *
                             std::max(glm::dot(v, m), 0.0);
            dvec3 r = glm::reflect(-v, glm::normalize(m));
            r.z = std::max(r.z, 0.0);
            sum += w * radiance(glm::normalize(r));
            total += w;
          }
        const double want = sum / total;
        const int counts[3] = {1, 4, 16};
        for (int c = 0; c < 3; ++c) {
          const double error = std::abs(taps_mean(v, sigma_sq, counts[c]) / want - 1);
          worst[c] = std::max(worst[c], error);
          const double bound = counts[c] == 16 ? 0.07 : counts[c] == 4 ? 0.16 : HUGE_VAL;
          EXPECT_LT(error, bound) << counts[c] << " taps, slope variance " << sigma_sq.x << ", view "
                                  << view_elevation_deg << " deg down at azimuth " << view_azimuth_deg;
        }
      }
  EXPECT_GT(worst[0], 2.0);  // the mirror direction alone
  EXPECT_LT(worst[2], worst[1]);
  std::printf("  reflected sky across the lobe vs brute force, worst: mirror direction %.3g, 4 taps %.3g, 16 taps "
              "%.3g\n", worst[0], worst[1], worst[2]);
}

TEST(OceanBrdf, ImageRowIntegralIsTheGaussianOverTheRow) {
  const dvec2 sigma_sq(0.01, 0.004), slope0(0.05, -0.02), rate(0.6, 0.3);
  for (double half_width : {1e-4, 2e-3, 4.4e-3, 0.05}) {
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double delta = -half_width + (i + 0.5) * 2 * half_width / n;
      sum += glsl::ocean_slope_pdf(slope0 + rate * delta, sigma_sq) * 2 * half_width / n;
    }
    EXPECT_NEAR(glsl::ocean_slope_pdf_row(slope0, rate, sigma_sq, half_width) / sum, 1.0, 1e-6) << half_width;
  }
}

TEST(OceanBrdf, FiniteAtEveryExtreme) {
  for (double variance : {2e-5, 1e-3, 0.05, 0.3})
    for (double view_zenith_deg : {0.0, 45.0, 89.0, 89.99, 90.0})
      for (double sun_zenith_deg : {0.0, 60.0, 89.0, 90.0, 92.0}) {
        const dvec3 v = direction(view_zenith_deg * kDegree, 2.0), l = direction(sun_zenith_deg * kDegree, 1.0);
        const dvec2 sigma_sq(variance, 0.6 * variance);
        const double values[] = {glsl::ocean_sun_reflectance(v, l, sigma_sq), glsl::ocean_smith_lambda(v, sigma_sq),
                                 glsl::ocean_mean_fresnel(v.z, std::sqrt(glsl::ocean_variance_along(v, sigma_sq))),
                                 glsl::ocean_foam_coverage(0.1, 0.3, 0.0),
                                 glsl::ocean_slope_pdf_row(dvec2(0.1, 0.2), dvec2(0.0, 0.0), sigma_sq, 0.004)};
        for (double value : values) EXPECT_TRUE(std::isfinite(value)) << variance << " " << view_zenith_deg;
      }
}

}  // namespace
}  // namespace morgana::ocean
