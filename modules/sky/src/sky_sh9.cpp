#include "morgana/sky/sky_sh9.hpp"

#include <cmath>
#include <vector>

#include "morgana/engine/error.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::sky {
namespace {

constexpr double kPi = 3.14159265358979323846;
// [Ramamoorthi & Hanrahan 2001] eq. 3: the real SH constants.
const double kY00 = 0.5 * std::sqrt(1.0 / kPi), kY1 = std::sqrt(3.0 / (4.0 * kPi)), kY2 = 0.5 * std::sqrt(15.0 / kPi),
             kY20 = 0.25 * std::sqrt(5.0 / kPi), kY22 = 0.25 * std::sqrt(15.0 / kPi);
// The clamped cosine's SH coefficients, per band l ([Ramamoorthi & Hanrahan 2001] eq. 9).
constexpr double kBandCosine[3] = {kPi, 2.0 * kPi / 3.0, kPi / 4.0};
constexpr int kBandOf[9] = {0, 1, 1, 1, 2, 2, 2, 2, 2};

struct Node {
  double x, w;
};

// Gauss-Legendre nodes and weights on [0, 1]: Newton on P_n from the Chebyshev guesses (Numerical Recipes gauleg).
std::vector<Node> gauss_legendre_unit(int n) {
  std::vector<Node> nodes(n);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = 0.0;
      for (int k = 1; k <= n; ++k) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p2) / k;
      }
      derivative = n * (z * p0 - p1) / (z * z - 1.0);
      const double step = p0 / derivative;
      z -= step;
      if (std::abs(step) < 1e-15) break;
    }
    const double w = 2.0 / ((1.0 - z * z) * derivative * derivative);
    nodes[i] = {0.5 * (1.0 + z), 0.5 * w};
    nodes[n - 1 - i] = {0.5 * (1.0 - z), 0.5 * w};
  }
  return nodes;
}

}  // namespace

std::array<double, 9> sh9_basis(const glm::dvec3& d) {
  return {kY00,          kY1 * d.y, kY1 * d.z, kY1 * d.x, kY2 * d.x * d.y, kY2 * d.y * d.z,
          kY20 * (3.0 * d.z * d.z - 1.0), kY2 * d.x * d.z, kY22 * (d.x * d.x - d.y * d.y)};
}

glm::dvec3 sh9_radiance(const Sh9& sh, const glm::dvec3& direction) {
  const std::array<double, 9> y = sh9_basis(direction);
  glm::dvec3 l(0.0);
  for (int i = 0; i < 9; ++i) l += y[i] * sh.coefficients[i];
  return l;
}

glm::dvec3 sh9_irradiance(const Sh9& sh, const glm::dvec3& normal) {
  const std::array<double, 9> y = sh9_basis(normal);
  glm::dvec3 e(0.0);
  for (int i = 0; i < 9; ++i) e += kBandCosine[kBandOf[i]] * y[i] * sh.coefficients[i];
  return e;
}

SkySh9 sky_sh9(const CookedSky& sky, double sun_azimuth, const Sh9Below& below, int zenith_nodes, int azimuth_nodes) {
  require_range("sky_sh9 zenith_nodes", zenith_nodes, 1, 256);
  require_range("sky_sh9 azimuth_nodes", azimuth_nodes, 1, 1024);
  require_range("sky_sh9 sun_azimuth (rad)", sun_azimuth, -4.0 * kPi, 4.0 * kPi);
  for (int c = 0; c < 3; ++c) require_range("sky_sh9 water_reflectance", below.water_reflectance[c], 0.0, 1.0);
  const double d_phi = kPi / azimuth_nodes;
  SkySh9 out;
  glm::dvec3 sea_reflected(0.0);  // integral of F L cos(theta): the sky's light the flat sea mirrors upwards
  double water_transmitted = 0;   // integral of (1 - F) cos(theta): the light the water body receives, per E_up / pi
  for (const Node& node : gauss_legendre_unit(zenith_nodes)) {
    const double cos_theta = node.x, sin_theta = std::sqrt(1.0 - cos_theta * cos_theta), theta = std::acos(cos_theta);
    const double fresnel = glsl::ocean_mean_fresnel(cos_theta, 0.0), weight = 2.0 * node.w * d_phi;
    water_transmitted += (1.0 - fresnel) * cos_theta * weight * azimuth_nodes;
    for (int j = 0; j < azimuth_nodes; ++j) {
      const double phi = (j + 0.5) * d_phi;  // from the sun's azimuth; the same radiance at -phi
      const glm::dvec3 l = sky_rgb(sky, theta, phi) * (0.5 * weight);
      out.up_irradiance += 2.0 * cos_theta * l;
      sea_reflected += 2.0 * fresnel * cos_theta * l;
      for (const double azimuth : {sun_azimuth + phi, sun_azimuth - phi}) {
        const glm::dvec3 direction(sin_theta * std::sin(azimuth), sin_theta * std::cos(azimuth), cos_theta);
        const std::array<double, 9> y = sh9_basis(direction);
        for (int i = 0; i < 9; ++i) out.radiance.coefficients[i] += y[i] * l;
      }
    }
  }
  if (below.sea) {
    out.sea_radiance = (sea_reflected + water_transmitted * below.water_reflectance * out.up_irradiance / kPi) / kPi;
    // The lower hemisphere's indicator: L_00 = 2 pi Y_00, L_10 = -pi sqrt(3 / (4 pi)), no other l <= 2 term.
    out.radiance.coefficients[0] += 2.0 * kPi * kY00 * out.sea_radiance;
    out.radiance.coefficients[2] -= kPi * kY1 * out.sea_radiance;
  }
  return out;
}

}  // namespace morgana::sky
