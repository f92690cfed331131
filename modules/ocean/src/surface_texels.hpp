#pragma once
// The texels of a SurfaceQuery's field at time t, in double: the packed spectra of every mode at t and their
// inverse DFT y = Σ x e^{+2πi (column·i + row·j)/n} (the GPU FFT's, unnormalised), at the texels asked for
// (direct summation) or at all of them (KissFFT).
#include <vector>

#include "morgana/ocean/surface_query.hpp"

namespace morgana::ocean {

using CascadeModes = std::vector<std::vector<SurfaceQuery::Mode>>;

// Per cascade and mode: the displacement and slope spectra of ocean_wave_planes at t, and their d/dt (rate).
std::vector<std::vector<FieldSample>> mode_spectra(const CascadeModes& modes, double time_s, double choppiness);

// Both keep references to `modes`: use the source while they live.
TexelSource direct_sum_texels(const CascadeModes& modes, std::vector<std::vector<FieldSample>> spectra,
                              std::uint32_t size);
TexelSource fft_texels(const CascadeModes& modes, const std::vector<std::vector<FieldSample>>& spectra,
                       std::uint32_t size);

}  // namespace morgana::ocean
