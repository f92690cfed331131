#include "morgana/sun/sun_bands.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "morgana/engine/error.hpp"
#include "morgana/sky/colour.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::sun {
namespace {

constexpr double kFitElevation = 10.0 * M_PI / 180.0;  // Beer-Lambert fit of tau between the zenith and here

// Hosek-Wilkie band k at the model's own wavelength.
struct ModelBand {
  double top_radiance = 0.0, optical_depth = 0.0;
  std::array<double, 6> limb{};
};

// Solves the 6x6 Vandermonde system p(mu_j) = r_j (Gaussian elimination with partial pivoting).
std::array<double, 6> polynomial_through(const std::array<double, 6>& mu, const std::array<double, 6>& r) {
  double a[6][7];
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) a[j][i] = std::pow(mu[j], i);
    a[j][6] = r[j];
  }
  for (int c = 0; c < 6; ++c) {
    int pivot = c;
    for (int j = c + 1; j < 6; ++j)
      if (std::abs(a[j][c]) > std::abs(a[pivot][c])) pivot = j;
    std::swap(a[c], a[pivot]);
    for (int j = 0; j < 6; ++j)
      if (j != c) {
        const double f = a[j][c] / a[c][c];
        for (int i = c; i < 7; ++i) a[j][i] -= f * a[c][i];
      }
  }
  std::array<double, 6> out;
  for (int i = 0; i < 6; ++i) out[i] = a[i][6] / a[i][i];
  return out;
}

ModelBand model_band(double turbidity, int k) {
  ModelBand m;
  const double zenith = sky::solar_radiance(turbidity, k, M_PI / 2, 0.0);
  const double low = sky::solar_radiance(turbidity, k, kFitElevation, 0.0);
  if (zenith > 0.0 && low > 0.0) {
    m.optical_depth = std::log(zenith / low) / (glsl::kasten_young_air_mass(kFitElevation) - 1.0);
    m.top_radiance = zenith * std::exp(m.optical_depth);
  }
  // The sky module gives the limb darkening only through solar_radiance: the degree-5 polynomial is recovered
  // exactly from six values of mu (relative to the centre, so normalised to 1 there).
  std::array<double, 6> mu, ratio;
  for (int j = 0; j < 6; ++j) {
    mu[j] = 0.02 + 0.196 * j;
    const double gamma = std::asin(std::sqrt(1.0 - mu[j] * mu[j]) * std::sin(sky::kSolarRadius));
    ratio[j] = zenith > 0.0 ? sky::solar_radiance(turbidity, k, M_PI / 2, gamma) / zenith : 0.0;
  }
  if (zenith > 0.0) m.limb = polynomial_through(mu, ratio);
  return m;
}

// Weights of the table bands that make up the value at wavelength `nm`: linear between the nearest bands below
// and above, the end band alone outside them.
std::vector<std::pair<std::size_t, double>> hat(const std::vector<double>& bands, double nm) {
  std::size_t below = bands.size(), above = bands.size();
  for (std::size_t b = 0; b < bands.size(); ++b) {
    if (bands[b] <= nm && (below == bands.size() || bands[b] > bands[below])) below = b;
    if (bands[b] >= nm && (above == bands.size() || bands[b] < bands[above])) above = b;
  }
  if (below == bands.size()) return {{above, 1.0}};
  if (above == bands.size() || bands[above] == bands[below]) return {{below, 1.0}};
  const double f = (nm - bands[below]) / (bands[above] - bands[below]);
  return {{below, 1.0 - f}, {above, f}};
}

}  // namespace

double SunBand::radiance(double air_mass, double mu) const {
  const double l = glsl::solar_limb_darkening(glsl::vec3(limb[0], limb[1], limb[2]), glsl::vec3(limb[3], limb[4], limb[5]), mu);
  return top_radiance * std::exp(-optical_depth * air_mass) * l;
}

std::vector<SunBand> sun_bands(const std::vector<double>& table_bands_nm, double turbidity) {
  require_range("turbidity", turbidity, 1.0, 10.0);
  require_range("bands_nm (count)", static_cast<double>(table_bands_nm.size()), 1, 64);
  for (std::size_t b = 0; b < table_bands_nm.size(); ++b)
    require_range("bands_nm[" + std::to_string(b) + "]", table_bands_nm[b], 300.0, 1690.0);

  std::array<ModelBand, sky::kSpectralBands> model;
  for (int k = 0; k < sky::kSpectralBands; ++k) model[k] = model_band(turbidity, k);
  std::vector<double> model_nm(sky::kSpectralBands);
  for (int k = 0; k < sky::kSpectralBands; ++k) model_nm[k] = sky::band_wavelength_nm(k);

  std::vector<glm::dvec3> weight(table_bands_nm.size(), glm::dvec3(0.0));
  for (int k = 0; k < sky::kSpectralBands; ++k) {
    sky::Spectrum unit{};
    unit[k] = 1.0;
    const glm::dvec3 rgb = sky::spectrum_to_linear_srgb(unit);
    for (auto [b, w] : hat(table_bands_nm, model_nm[k])) weight[b] += w * rgb;
  }
  std::vector<SunBand> out;
  for (std::size_t b = 0; b < table_bands_nm.size(); ++b) {
    if (weight[b] == glm::dvec3(0.0)) continue;
    SunBand band;
    band.table_row = b;
    band.wavelength_nm = table_bands_nm[b];
    band.rgb_weight = weight[b];
    for (auto [k, w] : hat(model_nm, table_bands_nm[b])) {  // the model's values at the band's wavelength
      band.top_radiance += w * model[k].top_radiance;
      band.optical_depth += w * model[k].optical_depth;
      for (int i = 0; i < 6; ++i) band.limb[i] += w * model[k].limb[i];
    }
    out.push_back(band);
  }
  // In the spectrum's order: the sun pass reads each band's neighbours (sun_band_spread).
  std::sort(out.begin(), out.end(), [](const SunBand& a, const SunBand& b) { return a.wavelength_nm < b.wavelength_nm; });
  return out;
}

}  // namespace morgana::sun
