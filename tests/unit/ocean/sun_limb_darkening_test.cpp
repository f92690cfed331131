// The disc's limb darkening as the sea's glitter and whitecaps use it: the per-channel polynomial against the
// model's spectral sun carried through the colour conversion, and the row and disc means against quadrature.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "common/glsl_cpp.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/sky/colour.hpp"
#include "morgana/sky/solar.hpp"

namespace morgana::ocean {
namespace {

constexpr double kPi = 3.14159265358979323846, kDegree = kPi / 180.0;

glm::dvec3 limb_at(std::array<glm::dvec3, 6> c, double mu) { return glsl::ocean_limb_darkening(c.data(), mu); }

// RGB(mu) / RGB(centre) of the model's spectral disc (solar_spectrum at the angle from the centre where mu is
// reached) equals the channel polynomial: the conversion is linear. Blue at the lowest sun is out of gamut (its
// coefficients are green's) and is left out there, as is a sun the model gives no light (turbidity 10 at 0 deg).
TEST(SunLimbDarkening, ChannelPolynomialsAreTheModelsSpectralDiscInColour) {
  double worst = 0;
  for (const double turbidity : {1.0, 3.0, 10.0})
    for (const double elevation_deg : {0.0, 2.0, 10.0, 45.0}) {
      const double elevation = elevation_deg * kDegree;
      const SunLight light = sun_light(turbidity, elevation);
      const glm::dvec3 centre = sky::spectrum_to_linear_srgb(sky::solar_spectrum(turbidity, elevation, 0.0));
      for (const double mu : {0.05, 0.3, 0.6, 0.9}) {
        const double gamma = std::asin(std::sqrt(1.0 - mu * mu) * std::sin(sky::kSolarRadius));
        const glm::dvec3 rgb = sky::spectrum_to_linear_srgb(sky::solar_spectrum(turbidity, elevation, gamma));
        const glm::dvec3 model = limb_at(light.limb_darkening, mu);
        for (int c = 0; c < 3; ++c) {
          if (!(centre[c] > 1e-2 * centre.r)) continue;  // out of gamut, or no disc at all (turbidity 10 at 0 deg)
          const double error = std::abs(model[c] - rgb[c] / centre[c]);
          worst = std::max(worst, error);
          EXPECT_LT(error, 1e-9) << "T " << turbidity << " sun " << elevation_deg << " mu " << mu << " channel " << c;
        }
      }
      // Darker towards the limb, more in blue than in red (the sun's own spectrum).
      const glm::dvec3 limb = limb_at(light.limb_darkening, 0.2);
      EXPECT_LT(limb.g, 0.75);  // also where the disc is dark: the shape is a real one
      EXPECT_GT(limb.g, 0.3);
      if (centre.b > 1e-2 * centre.r) EXPECT_LT(limb.b, limb.r);
    }
  std::printf("channel limb polynomials vs the spectral model: worst %.2g\n", worst);
}

// The row's darkening (the glitter's rows) against the midpoint rule over the row of the slope Gaussian times the
// limb darkening: a flat and a broad weight (the row's mean), a narrow one inside the row (the limb where the sea
// mirrors it) and one peaking past the row's end; and the disc mean (the whitecaps' sun) against rings.
TEST(SunLimbDarkening, RowAndDiscMeansAreTheQuadratures) {
  const SunLight light = sun_light(3.0, 5.0 * kDegree);
  std::array<glm::dvec3, 6> limb = light.limb_darkening;
  const int n = 20000;
  const double half_width = 4.4e-3;
  const glm::dvec2 sigma_sq(2e-4, 1e-4);
  struct Case {
    glm::dvec2 slope0, rate;
    double tolerance;  // relative
  };
  double worst = 0;
  // The last weight peaks 1.4 half-widths past the row's end and reaches into it with its tail alone: the limb's
  // steep end, the row's least light.
  for (const Case& weight : {Case{{0.01, 0.0}, {0.0, 0.0}, 5e-3}, Case{{0.0, 0.003}, {0.1, 0.2}, 5e-3},
                             Case{{0.0, 0.004}, {0.5, -3.0}, 5e-3}, Case{{0.0, 0.02}, {0.0, -2.0}, 5e-3},
                             Case{{0.0, -0.05}, {0.0, 8.0}, 0.015}})
    for (const double chord : {0.05, 0.6, 1.0}) {
      glm::dvec3 sum(0.0);
      double total = 0;
      for (int i = 0; i < n; ++i) {
        const double delta = half_width * (-1.0 + (i + 0.5) * 2.0 / n), u = delta / half_width;
        const glm::dvec2 z = weight.slope0 + weight.rate * delta;
        const double w = std::exp(-0.5 * (z.x * z.x / sigma_sq.x + z.y * z.y / sigma_sq.y));
        sum += w * limb_at(limb, chord * std::sqrt(1.0 - u * u));
        total += w;
      }
      const glm::dvec3 want = sum / total;
      const glm::dvec3 got =
          glsl::ocean_row_limb_darkening(limb.data(), weight.slope0, weight.rate, sigma_sq, half_width, chord);
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(got[c] / want[c] - 1));
        EXPECT_NEAR(got[c] / want[c], 1.0, weight.tolerance) << "rate " << weight.rate.y << " chord " << chord;
      }
    }
  std::printf("row limb darkening vs quadrature: worst %.2g\n", worst);
  const int rings = 4000;
  glm::dvec3 disc(0.0);
  for (int i = 0; i < rings; ++i) {  // of equal width in r
    const double r = (i + 0.5) / rings;
    disc += limb_at(limb, std::sqrt(1.0 - r * r)) * (2.0 * r / rings);
  }
  const glm::dvec3 formula = glsl::ocean_disc_limb_darkening(limb.data());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(formula[c], disc[c], 1e-5);
  // The disc-centre radiance overstates the disc's light by the inverse of this mean.
  EXPECT_GT(formula.g, 0.75);
  EXPECT_LT(formula.g, 0.9);
  const glm::dvec3 mean_radiance = disc_mean_radiance(light);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean_radiance[c], light.radiance[c] * formula[c], 1e-12 * light.radiance[c]);
  std::printf("disc-mean limb darkening (T 3, sun 5 deg): %.4f %.4f %.4f\n", formula.r, formula.g, formula.b);
}

}  // namespace
}  // namespace morgana::ocean
