#pragma once
// The sun's radiance per refraction-table band and how each band adds to linear sRGB (CPU, double). The model
// (shaders/common/sun_image.glsl): L_b(m, mu) = K_b exp(-tau_b m) limb_b(mu), m the table's air mass of the ray.
//  - K_b, tau_b: the Hosek-Wilkie 2013 solar radiance's own extinction. tau_b = ln(L(90°) / L(10°)) / (m_KY(10°) - 1)
//    (Kasten & Young 1989 air mass); Beer-Lambert with it reproduces the model within 1.5% from 90° to 10°
//    (tests/unit/sun), and K_b = L(90°) e^tau_b. Lower down the bent ray's air mass (the table's) replaces the
//    model's geometry, which knows no refraction (at 5° ours is 2% darker at 560 nm, 12% at 400 nm).
//  - limb_b: the model's limb darkening (c0..c5), normalised to 1 at the disc centre.
//  - rgb_weight: the band's sample joins its neighbours linearly in wavelength; the Hosek-Wilkie wavelengths
//    320..720 nm are read off that line (held at the end bands) and go to linear sRGB through the sky module's CIE
//    1931 integration (morgana::sky::spectrum_to_linear_srgb). So each band's image is weighted by the colour its
//    wavelength stands for, and a band no Hosek-Wilkie wavelength needs (the sRGB representatives 612/549/465 nm of
//    the default table, which coincide with none and lie between 40 nm bands) gets weight 0 and is left out.
#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "morgana/engine/export.hpp"

namespace morgana::sun {

struct MORGANA_API SunBand {
  std::size_t table_row = 0;       // band index in the refraction table
  double wavelength_nm = 0.0;
  glm::dvec3 rgb_weight{0.0};      // linear sRGB per W m^-2 sr^-1 nm^-1 of this band
  double top_radiance = 0.0;       // K_b, W m^-2 sr^-1 nm^-1 (disc centre, air mass 0)
  double optical_depth = 0.0;      // tau_b at the zenith
  std::array<double, 6> limb{};    // normalised limb darkening coefficients, constant first
  // Spectral radiance of the disc at limb parameter mu (1 centre, 0 limb) along a ray of air mass m.
  double radiance(double air_mass, double mu) const;
};

// The bands of a table (wavelengths in nm, in table order) that carry weight, in increasing wavelength (each names
// its table_row), for a turbidity in [1, 10].
// Throws InputError for a bad turbidity or band list.
MORGANA_API std::vector<SunBand> sun_bands(const std::vector<double>& table_bands_nm, double turbidity);

}  // namespace morgana::sun
