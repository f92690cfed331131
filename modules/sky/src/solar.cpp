// The 2013 solar radiance: a cubic per elevation piece for the disc centre, times limb darkening (shared formulas
// in shaders/common/hosek_wilkie_sun.glsl).
#include <algorithm>
#include <numbers>

#include "dataset.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::sky {
namespace {

constexpr int kPieces = 45, kCoefficients = 4, kLimbCoefficients = 6;

// Disc-centre radiance of `band` for the tabulated turbidity `row` (0-based).
double centre_radiance(int row, int band, int piece, double x) {
  const double* c = dataset::tables().sun_rad_spec.values.data() +
                    ((static_cast<std::size_t>(row) * kPieces + piece) * kSpectralBands + band) * kCoefficients;
  return glsl::solar_cubic(glsl::vec4(c[0], c[1], c[2], c[3]), x);
}

double limb_darkening(int band, double gamma) {
  const std::array<double, 6> c = solar_limb_coefficients(band);
  return glsl::solar_limb_darkening(glsl::vec3(c[0], c[1], c[2]), glsl::vec3(c[3], c[4], c[5]),
                                    glsl::solar_disc_mu(gamma, kSolarRadius));
}

}  // namespace

std::array<double, 6> solar_limb_coefficients(int band) {
  require_range("band", band, 0, kSpectralBands - 1);
  const double* c = dataset::tables().sun_ld_spec.values.data() + band * kLimbCoefficients;
  return {c[0], c[1], c[2], c[3], c[4], c[5]};
}

double solar_radiance(double turbidity, int band, double view_elevation, double gamma) {
  require_range("turbidity", turbidity, 1.0, 10.0);
  require_range("band", band, 0, kSpectralBands - 1);
  require_range("view_elevation (radians)", view_elevation, -std::numbers::pi / 2, std::numbers::pi / 2);
  require_range("gamma (radians)", gamma, 0.0, std::numbers::pi);
  if (gamma > kSolarRadius) return 0.0;  // outside the disc (the authors' code leaks c0 here)

  const int piece = glsl::solar_elevation_piece(view_elevation);
  const double x = glsl::solar_piece_offset(view_elevation, piece);
  // Linear in turbidity between the tabulated rows, as the sky (turbidity 10 uses its row alone).
  const int low = std::min(static_cast<int>(turbidity), 9) - 1;
  const double weight = turbidity - (low + 1);
  const double centre = (1 - weight) * centre_radiance(low, band, piece, x) + weight * centre_radiance(low + 1, band, piece, x);
  return centre * limb_darkening(band, gamma);
}

Spectrum solar_spectrum(double turbidity, double view_elevation, double gamma) {
  Spectrum bands;
  for (int b = 0; b < kSpectralBands; ++b) bands[b] = solar_radiance(turbidity, b, view_elevation, gamma);
  return bands;
}

}  // namespace morgana::sky
