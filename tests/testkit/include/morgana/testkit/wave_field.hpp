#pragma once
// CPU reference of the whole wave-field pipeline, in double with FFTW: h0 -> h(k, t) (ω·t reduced mod 2π in
// double) -> packed spectra (the formula in shaders/common/ocean_spectrum_update.glsl) -> inverse 2D FFT.
// The GPU path produces the same two planes per cascade in fp32.
#include <complex>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "morgana/ocean/cascade.hpp"
#include "morgana/ocean/surface_query.hpp"

namespace morgana::ocean {

// A computed field of one cascade, n x n texels, row-major (x along a row):
//   displacement = (λDx, λDy, h, λDxy), slope = (hx, hy, λDxx, λDyy)   (metres; slopes dimensionless)
struct WaveField {
  std::uint32_t size = 0;
  double patch_m = 0;
  std::vector<glm::dvec4> displacement;
  std::vector<glm::dvec4> slope;

  double jacobian(std::size_t texel) const;  // Jacobian of the choppy displacement (ocean_surface.glsl)
};

// The packed spectra at time t: planes[0..n²) = displacement spectrum, [n², 2n²) = slope spectrum, FFT order.
// time_s in [0, 4.29e9) s, choppiness in [0, 4].
std::vector<glm::dvec4> spectrum_planes(const Spectrum& spectrum, const Cascade& cascade,
                                        const std::vector<std::complex<double>>& h0, double time_s,
                                        double choppiness);

// In-place inverse 2D FFT (y = Σ x e^{+2πi...}, unnormalised) of `plane_count` packed planes of n x n vec4
// (two complex values each), by FFTW in double.
void inverse_fft_planes(std::vector<glm::dvec4>& planes, std::uint32_t size, std::uint32_t plane_count);

// The texels of one field per cascade (the reference's or the GPU's read back) for ocean::sample_field and
// surface_above; rate 0 (neither holds a time derivative). The source refers to `cascades`.
TexelSource field_texels(const std::vector<WaveField>& cascades);

WaveField compute_wave_field(const Spectrum& spectrum, const Cascade& cascade,
                             const std::vector<std::complex<double>>& h0, double time_s, double choppiness = 1);

}  // namespace morgana::ocean
