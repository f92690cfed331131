// The sky's SH9 and its irradiance against brute-force quadrature of the cosine-weighted sky, and the projection
// against skies whose SH is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "morgana/engine/error.hpp"
#include "morgana/sky/sky_sh9.hpp"

namespace morgana::sky {
namespace {

constexpr double kPi = 3.14159265358979323846, kDegree = kPi / 180.0;
constexpr double kSunAzimuth = 250.0 * kDegree;

glm::dvec3 world(double azimuth, double elevation) {
  return {std::cos(elevation) * std::sin(azimuth), std::cos(elevation) * std::cos(azimuth), std::sin(elevation)};
}

// Up, horizontal towards and away from the sun, 45 deg up towards and away from it.
std::vector<glm::dvec3> normals() {
  return {{0, 0, 1}, world(kSunAzimuth, 0), world(kSunAzimuth + kPi, 0), world(kSunAzimuth, 45 * kDegree),
          world(kSunAzimuth + kPi, 45 * kDegree)};
}

// E(n) = integral of L max(n . w, 0) over the sphere: midpoint rule, 0.5 deg x 1 deg (4x finer changes no bound).
// Below the horizon 0, or with the sea the flat sea's mean radiance of Sh9Below (Schlick's Fresnel written out here).
std::vector<glm::dvec3> brute_force_irradiance(const CookedSky& sky, const std::vector<glm::dvec3>& ns,
                                               const Sh9Below& below, glm::dvec3* sea_radiance = nullptr) {
  constexpr int zenith = 180, azimuth = 360;
  const double d_theta = 0.5 * kPi / zenith, d_phi = 2 * kPi / azimuth;
  std::vector<glm::dvec3> e(ns.size(), glm::dvec3(0.0));
  glm::dvec3 up(0.0), reflected(0.0);
  double transmitted = 0;
  for (int i = 0; i < zenith; ++i) {
    const double theta = (i + 0.5) * d_theta, solid_angle = std::sin(theta) * d_theta * d_phi;
    const double fresnel = 0.02 + 0.98 * std::pow(1.0 - std::cos(theta), 5.0);
    for (int j = 0; j < azimuth; ++j) {
      const double phi = (j + 0.5) * d_phi - kPi;
      const glm::dvec3 l = sky_rgb(sky, theta, phi) * solid_angle;
      const glm::dvec3 w = world(kSunAzimuth + phi, 0.5 * kPi - theta);
      up += w.z * l;
      reflected += fresnel * w.z * l;
      transmitted += (1.0 - fresnel) * w.z * solid_angle;
      for (std::size_t k = 0; k < ns.size(); ++k) e[k] += std::max(glm::dot(ns[k], w), 0.0) * l;
    }
  }
  if (below.sea) {
    const glm::dvec3 sea = (reflected + transmitted * below.water_reflectance * up / kPi) / kPi;
    if (sea_radiance) *sea_radiance = sea;
    for (std::size_t k = 0; k < ns.size(); ++k) e[k] += 0.5 * kPi * (1.0 - ns[k].z) * sea;  // a uniform hemisphere
  }
  return e;
}

double relative_error(const glm::dvec3& value, const glm::dvec3& reference) {
  double worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(value[c] - reference[c]) / reference[c]);
  return worst;
}

const Sh9Below kSea{true, {10.0 / 2550.0, 40.0 / 2550.0, 120.0 / 2550.0}};

// The worst relative error of the SH9's irradiance over normals, sun elevations and turbidities; the up
// irradiance (exact, no SH) against the brute force.
struct Errors {
  double sh9 = 0, of_up = 0, up = 0;  // relative; |error| / |E(up)|; the up irradiance without SH
};
Errors irradiance_errors(const Sh9Below& below) {
  Errors worst;
  for (const double turbidity : {1.0, 10.0})
    for (const double elevation_deg : {-4.0, 0.0, 5.0, 30.0}) {
      const CookedSky sky = cook(turbidity, 0.1, elevation_deg * kDegree);
      const SkySh9 sh = sky_sh9(sky, kSunAzimuth, below);
      const std::vector<glm::dvec3> ns = normals();
      const std::vector<glm::dvec3> reference = brute_force_irradiance(sky, ns, below);
      const std::vector<glm::dvec3> up = brute_force_irradiance(sky, {{0, 0, 1}}, {});
      std::printf("T %4.1f sun %5.1f deg:", turbidity, elevation_deg);
      for (std::size_t k = 0; k < ns.size(); ++k) {
        const glm::dvec3 e = sh9_irradiance(sh.radiance, ns[k]);
        worst.sh9 = std::max(worst.sh9, relative_error(e, reference[k]));
        worst.of_up = std::max(worst.of_up, glm::length(e - reference[k]) / glm::length(reference[0]));
        std::printf(" %5.2f%%", 100 * relative_error(e, reference[k]));
      }
      std::printf("\n");
      worst.up = std::max(worst.up, relative_error(sh.up_irradiance, up[0]));
    }
  return worst;
}

// Order 2 cannot hold the sky's structure that irradiance still sees (the bright horizon band of a clear sky,
// the circumsolar glow): measured against brute force, the worst normal is 7.0% off (turbidity 10, sun 30 deg,
// horizontal and facing away from the sun, a dim side), the up normal up to 5.6% (turbidity 1: the horizon band);
// as a share of the up irradiance every error is under 3%. The uniform sea below adds no truncation (exact).
// The up irradiance itself (no SH, the projection's quadrature) is within 0.03%.
TEST(SkySh9, IrradianceAgainstBruteForce) {
  const Errors alone = irradiance_errors({}), sea = irradiance_errors(kSea);
  RecordProperty("worst_irradiance_error", std::to_string(sea.sh9));
  std::printf("SH9 irradiance vs brute force: worst %.3f%% (%.3f%% of E_up) with the sea, %.3f%% without; up (no "
              "SH) %.4f%%\n", 100 * sea.sh9, 100 * sea.of_up, 100 * alone.sh9, 100 * sea.up);
  for (const Errors& e : {alone, sea}) {
    EXPECT_LT(e.sh9, 0.075);
    EXPECT_LT(e.of_up, 0.03);
    EXPECT_LT(e.up, 5e-4);
  }
  EXPECT_LE(sea.sh9, alone.sh9 + 1e-3);
}

// The sea's radiance against the brute force's.
TEST(SkySh9, SeaRadianceAgainstBruteForce) {
  for (const double turbidity : {1.0, 10.0})
    for (const double elevation_deg : {-4.0, 5.0, 30.0}) {
      const CookedSky sky = cook(turbidity, 0.1, elevation_deg * kDegree);
      glm::dvec3 reference(0.0);
      brute_force_irradiance(sky, {}, kSea, &reference);
      const glm::dvec3 sea = sky_sh9(sky, kSunAzimuth, kSea).sea_radiance;
      EXPECT_LT(relative_error(sea, reference), 1e-3) << turbidity << " " << elevation_deg;
      // the sea is a few percent of the sky: R0 = 2% near the zenith, far more at grazing
      const glm::dvec3 up = sky_sh9(sky, kSunAzimuth).up_irradiance / kPi;
      EXPECT_GT(sea.g, 0.02 * up.g);
      EXPECT_LT(sea.g, 0.3 * up.g);
    }
}

// The default (coarse) quadrature against a fine one: every normal's irradiance within 0.2%.
TEST(SkySh9, CoarseQuadratureWithinTwoTenthsOfAPercentOfAFineOne) {
  double worst = 0;
  for (const double turbidity : {1.0, 3.0, 10.0})
    for (const double elevation_deg : {-4.0, 0.0, 0.5, 2.0, 5.0, 15.0, 30.0, 60.0, 90.0}) {
      const CookedSky sky = cook(turbidity, 0.1, elevation_deg * kDegree);
      const SkySh9 coarse = sky_sh9(sky, kSunAzimuth, kSea), fine = sky_sh9(sky, kSunAzimuth, kSea, 64, 256);
      for (const glm::dvec3& n : normals()) {
        const double error = relative_error(sh9_irradiance(coarse.radiance, n), sh9_irradiance(fine.radiance, n));
        worst = std::max(worst, error);
        EXPECT_LT(error, 2e-3) << "T " << turbidity << " sun " << elevation_deg << " deg";
      }
      const double up = relative_error(coarse.up_irradiance, fine.up_irradiance);
      worst = std::max(worst, up);
      EXPECT_LT(up, 2e-3) << "T " << turbidity << " sun " << elevation_deg << " deg";
    }
  RecordProperty("worst_coarse_error", std::to_string(worst));
  std::printf("SH9 coarse (%d x %d) vs fine (64 x 256): worst %.4f%%\n", kSh9ZenithNodes, kSh9AzimuthNodes,
              100 * worst);
}

// The SH9 itself against a brute-force projection (the midpoint rule, 0.5 deg x 1 deg over the whole sphere, the
// sea's uniform radiance of the brute force below): the irradiance the two give, at 200 normals over the sphere,
// within 1% (measured: 0.2%), and every coefficient within 1% of the largest.
TEST(SkySh9, ProjectionWithinOnePercentOfABruteForceQuadrature) {
  constexpr int zenith = 360, azimuth = 360;  // over the sphere: theta in [0, pi]
  const double d_theta = kPi / zenith, d_phi = 2 * kPi / azimuth;
  std::vector<glm::dvec3> ns;
  for (int i = 0; i < 200; ++i) {  // a Fibonacci spiral
    const double z = 1.0 - (i + 0.5) / 100.0, r = std::sqrt(1.0 - z * z), phi = i * 2.399963229728653;
    ns.push_back({r * std::cos(phi), r * std::sin(phi), z});
  }
  double worst = 0, worst_coefficient = 0;
  for (const double turbidity : {1.0, 3.0, 10.0})
    for (const double elevation_deg : {-4.0, 0.0, 5.0, 30.0, 90.0}) {
      const CookedSky sky = cook(turbidity, 0.1, elevation_deg * kDegree);
      glm::dvec3 sea(0.0);
      brute_force_irradiance(sky, {}, kSea, &sea);
      Sh9 brute;
      for (int i = 0; i < zenith; ++i) {
        const double theta = (i + 0.5) * d_theta, solid_angle = std::sin(theta) * d_theta * d_phi;
        for (int j = 0; j < azimuth; ++j) {
          const double phi = (j + 0.5) * d_phi - kPi;
          const glm::dvec3 l = (theta < 0.5 * kPi ? sky_rgb(sky, theta, phi) : sea) * solid_angle;
          const std::array<double, 9> y = sh9_basis(world(kSunAzimuth + phi, 0.5 * kPi - theta));
          for (int k = 0; k < 9; ++k) brute.coefficients[k] += y[k] * l;
        }
      }
      const Sh9 sh = sky_sh9(sky, kSunAzimuth, kSea).radiance;
      for (const glm::dvec3& n : ns) {
        const double error = relative_error(sh9_irradiance(sh, n), sh9_irradiance(brute, n));
        worst = std::max(worst, error);
        EXPECT_LT(error, 0.01) << "T " << turbidity << " sun " << elevation_deg << " deg";
      }
      const double largest = glm::length(brute.coefficients[0]);
      for (int k = 0; k < 9; ++k) {
        const double error = glm::length(sh.coefficients[k] - brute.coefficients[k]) / largest;
        worst_coefficient = std::max(worst_coefficient, error);
        EXPECT_LT(error, 0.01) << "coefficient " << k << ", T " << turbidity << " sun " << elevation_deg << " deg";
      }
    }
  RecordProperty("worst_projection_error", std::to_string(worst));
  std::printf("SH9 (%d x %d) vs a brute-force projection: irradiance worst %.3f%%, coefficients %.3f%% of L_00\n",
              kSh9ZenithNodes, kSh9AzimuthNodes, 100 * worst, 100 * worst_coefficient);
}

// Why the truncation bound is not 1%: the best any 9 coefficients can do for the relative irradiance error over
// the upward normals (a minimax fit of E(n) = sum A_l L_lm Y_lm(n) to the brute force, Lawson's iteratively
// reweighted least squares) is still 5.4% in red, 2.8% in blue at turbidity 10, sun 30 deg (the projection: 11%, 4.4%).
TEST(SkySh9, NoNineCoefficientsHoldEveryUpwardNormalWithinOnePercent) {
  std::vector<glm::dvec3> ns;
  for (int i = 0; i < 400; ++i) {  // a Fibonacci spiral over the upper hemisphere
    const double z = 1.0 - (i + 0.5) / 400.0, r = std::sqrt(1.0 - z * z), phi = i * 2.399963229728653;
    ns.push_back({r * std::cos(phi), r * std::sin(phi), z});
  }
  const CookedSky sky = cook(10.0, 0.1, 30.0 * kDegree);
  const std::vector<glm::dvec3> reference = brute_force_irradiance(sky, ns, kSea);
  const Sh9 projection = sky_sh9(sky, kSunAzimuth, kSea).radiance;
  constexpr double kBand[9] = {kPi, 2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4, kPi / 4, kPi / 4, kPi / 4, kPi / 4};
  for (int c = 0; c < 3; ++c) {
    std::vector<double> weight(ns.size(), 1.0);
    std::array<double, 9> fit{};
    double fit_worst = 0, projection_worst = 0;
    for (int iteration = 0; iteration < 60; ++iteration) {
      double normal_equations[9][10] = {};  // weighted least squares on the relative error, solved by elimination
      for (std::size_t k = 0; k < ns.size(); ++k) {
        const std::array<double, 9> y = sh9_basis(ns[k]);
        const double w = weight[k] / (reference[k][c] * reference[k][c]);
        for (int i = 0; i < 9; ++i) {
          for (int j = 0; j < 9; ++j) normal_equations[i][j] += w * kBand[i] * y[i] * kBand[j] * y[j];
          normal_equations[i][9] += w * kBand[i] * y[i] * reference[k][c];
        }
      }
      for (int i = 0; i < 9; ++i)
        for (int r = i + 1; r < 9; ++r) {
          const double f = normal_equations[r][i] / normal_equations[i][i];
          for (int j = i; j < 10; ++j) normal_equations[r][j] -= f * normal_equations[i][j];
        }
      for (int i = 8; i >= 0; --i) {
        fit[i] = normal_equations[i][9];
        for (int j = i + 1; j < 9; ++j) fit[i] -= normal_equations[i][j] * fit[j];
        fit[i] /= normal_equations[i][i];
      }
      fit_worst = 0;
      double weight_sum = 0;
      for (std::size_t k = 0; k < ns.size(); ++k) {
        const std::array<double, 9> y = sh9_basis(ns[k]);
        double e = 0;
        for (int i = 0; i < 9; ++i) e += kBand[i] * y[i] * fit[i];
        const double error = std::abs(e - reference[k][c]) / reference[k][c];
        fit_worst = std::max(fit_worst, error);
        weight[k] *= error + 1e-12;
        weight_sum += weight[k];
      }
      for (double& w : weight) w *= ns.size() / weight_sum;
    }
    for (std::size_t k = 0; k < ns.size(); ++k)
      projection_worst = std::max(projection_worst, std::abs(sh9_irradiance(projection, ns[k])[c] - reference[k][c]) /
                                                        reference[k][c]);
    std::printf("channel %d: the projection's worst upward normal %.2f%%, the minimax fit's %.2f%%\n", c,
                100 * projection_worst, 100 * fit_worst);
    EXPECT_LT(fit_worst, projection_worst);  // the fit works
    EXPECT_GT(fit_worst, 0.02);  // and still no channel within 1%: the basis cannot hold the sky's structure
    EXPECT_LT(projection_worst, 3.0 * fit_worst);
  }
}

TEST(SkySh9, ConstantSphereIsExact) {
  Sh9 sh;
  sh.coefficients[0] = glm::dvec3(1.0, 2.0, 3.0) * (2.0 * std::sqrt(kPi));  // L = (1, 2, 3) everywhere
  for (const glm::dvec3& n : normals()) {
    const glm::dvec3 e = sh9_irradiance(sh, n), l = sh9_radiance(sh, n);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(e[c], kPi * (c + 1), 1e-12);
      EXPECT_NEAR(l[c], c + 1.0, 1e-12);
    }
  }
}

// A sky of one constant radiance 1. Alone: its SH is the hemisphere's indicator, exact (Gauss-Legendre integrates
// the degree <= 2 polynomials in cos(theta) exactly) and so is its irradiance, pi (1 + n_z) / 2 (the indicator has
// no even l >= 2 terms). Over a sea of water reflectance 1: F + (1 - F) E_up / pi = 1 below, the constant sphere.
TEST(SkySh9, UniformSkiesAreExact) {
  CookedSky sky = cook(3.0, 0.1, 0.3);
  for (ChannelParams& p : sky.rgb) p = {0, 0, 1, 0, 0, 0, 0, 0, 0, 1.0};  // F = (1 + A ...)(C + ...) = 1
  ASSERT_NEAR(sky_rgb(sky, 0.7, 0.2).g, 1.0, 1e-12);
  const SkySh9 alone = sky_sh9(sky, kSunAzimuth, {}, 3, 4);
  for (const glm::dvec3& n : normals())
    EXPECT_NEAR(sh9_irradiance(alone.radiance, n).r, 0.5 * kPi * (1.0 + n.z), 1e-12);
  EXPECT_NEAR(alone.up_irradiance.b, kPi, 1e-12);
  const SkySh9 sphere = sky_sh9(sky, kSunAzimuth, {true, glm::dvec3(1.0)}, 4, 4);  // F: degree 5, x Y: 7 = 2 n - 1
  EXPECT_NEAR(sphere.radiance.coefficients[0].g, 2.0 * std::sqrt(kPi), 1e-12);
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(glm::length(sphere.radiance.coefficients[i]), 0.0, 1e-12) << i;
}

TEST(SkySh9, RejectsBadQuadrature) {
  const CookedSky sky = cook(3.0, 0.1, 0.3);
  EXPECT_THROW(sky_sh9(sky, 0.0, {}, 0, 8), InputError);
  EXPECT_THROW(sky_sh9(sky, 0.0, {}, 8, 2000), InputError);
  EXPECT_THROW(sky_sh9(sky, 0.0, {true, glm::dvec3(0.1, 1.5, 0.1)}), InputError);
  EXPECT_THROW(sky_sh9(sky, std::nan("")), InputError);
}

}  // namespace
}  // namespace morgana::sky
