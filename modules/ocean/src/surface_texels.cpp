#include "surface_texels.hpp"

#include <kissfft/kissfft.hh>

#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <unordered_map>

#include "common/glsl_cpp.hpp"

namespace morgana::ocean {

std::vector<std::vector<FieldSample>> mode_spectra(const CascadeModes& modes, double time_s, double choppiness) {
  const double whole = std::floor(time_s);
  const auto time_whole = std::uint32_t(whole);
  const double time_fraction = time_s - whole;
  std::vector<std::vector<FieldSample>> spectra(modes.size());
  for (std::size_t c = 0; c < modes.size(); ++c) {
    spectra[c].resize(modes[c].size());
    for (std::size_t m = 0; m < modes[c].size(); ++m) {
      const SurfaceQuery::Mode& mode = modes[c][m];
      // The GPU's phase (ocean_phase.glsl) in double: exact to 2^-32 turn at any t.
      const double turns = glsl::ocean_phase_turns(mode.turns_fraction_hi, mode.turns_fraction_lo,
                                                   mode.turns_per_second, time_whole, time_fraction);
      const glm::dvec2 rotation = glsl::ocean_phase_rotation(turns);
      FieldSample& s = spectra[c][m];
      glsl::ocean_wave_planes(mode.h0_pair, rotation, mode.k, choppiness, s.displacement, s.slope);
      // d/dt of h0 e^{-iωt} + conj(h0(-k)) e^{+iωt}: the same planes of (-iω h0, +iω conj(h0(-k))).
      const double omega = 2 * pi * mode.turns_per_second;
      const glm::dvec4 h0_rate = omega * glm::dvec4(mode.h0_pair.y, -mode.h0_pair.x, -mode.h0_pair.w, mode.h0_pair.z);
      glm::dvec4 unused_slope;
      glsl::ocean_wave_planes(h0_rate, rotation, mode.k, choppiness, s.rate, unused_slope);
    }
  }
  return spectra;
}

namespace {
// a + b·e for the two complex values packed in a vec4 (x + iy, z + iw).
void add_rotated(glm::dvec4& a, const glm::dvec4& b, std::complex<double> e) {
  a.x += b.x * e.real() - b.y * e.imag();
  a.y += b.x * e.imag() + b.y * e.real();
  a.z += b.z * e.real() - b.w * e.imag();
  a.w += b.z * e.imag() + b.w * e.real();
}

std::vector<std::complex<double>> unit_roots(std::uint32_t n) {
  std::vector<std::complex<double>> roots(n);
  for (std::uint32_t q = 0; q < n; ++q) roots[q] = std::polar(1.0, 2 * pi * double(q) / double(n));
  return roots;
}
}  // namespace

TexelSource direct_sum_texels(const CascadeModes& modes, std::vector<std::vector<FieldSample>> spectra,
                              std::uint32_t size) {
  struct State {
    const CascadeModes* modes;
    std::vector<std::vector<FieldSample>> spectra;
    std::vector<std::complex<double>> roots;  // e^{2πi q/n}
    std::unordered_map<std::uint64_t, FieldSample> texels;  // the inversion revisits texels: each is summed once
  };
  auto state = std::make_shared<State>(State{&modes, std::move(spectra), unit_roots(size), {}});
  return [state, mask = size - 1](std::uint32_t cascade, std::uint32_t column, std::uint32_t row) {
    const std::uint64_t key = (std::uint64_t(cascade) << 40) | (std::uint64_t(row) << 20) | column;
    auto [slot, fresh] = state->texels.try_emplace(key);
    if (!fresh) return slot->second;
    const std::vector<SurfaceQuery::Mode>& modes = (*state->modes)[cascade];
    const std::vector<FieldSample>& spectra = state->spectra[cascade];
    FieldSample& texel = slot->second;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      // e^{+2πi (column_k·column + row_k·row)/n}: FFT index ≡ signed index mod n.
      const std::complex<double> e = state->roots[(modes[m].column * column + modes[m].row * row) & mask];
      add_rotated(texel.displacement, spectra[m].displacement, e);
      add_rotated(texel.slope, spectra[m].slope, e);
      add_rotated(texel.rate, spectra[m].rate, e);
    }
    return texel;
  };
}

TexelSource fft_texels(const CascadeModes& modes, const std::vector<std::vector<FieldSample>>& spectra,
                       std::uint32_t size) {
  // Six complex planes per cascade: (displacement, slope, rate) × (xy, zw) halves.
  using Plane = std::vector<std::complex<double>>;
  using Planes = std::array<Plane, 6>;
  const std::size_t elements = std::size_t(size) * size;
  auto grids = std::make_shared<std::vector<Planes>>(modes.size());
  const kissfft<double> inverse(size, true);  // y = Σ x e^{+2πi jq/n}, unnormalised
  Plane line(size);
  for (std::size_t c = 0; c < modes.size(); ++c) {
    Planes& planes = (*grids)[c];
    for (Plane& plane : planes) plane.assign(elements, 0.0);
    std::vector<bool> row_used(size, false);
    for (std::size_t m = 0; m < modes[c].size(); ++m) {
      const std::size_t e = std::size_t(modes[c][m].row) * size + modes[c][m].column;
      row_used[modes[c][m].row] = true;
      const FieldSample& s = spectra[c][m];
      const glm::dvec4* fields[3] = {&s.displacement, &s.slope, &s.rate};
      for (int f = 0; f < 3; ++f) {
        planes[2 * f][e] = {fields[f]->x, fields[f]->y};
        planes[2 * f + 1][e] = {fields[f]->z, fields[f]->w};
      }
    }
    for (Plane& plane : planes) {
      // Rows first (a cascade's band leaves whole rows empty), then columns.
      for (std::uint32_t row = 0; row < size; ++row) {
        if (!row_used[row]) continue;
        inverse.transform(&plane[std::size_t(row) * size], line.data());
        std::copy(line.begin(), line.end(), plane.begin() + std::ptrdiff_t(row) * size);
      }
      for (std::uint32_t column = 0; column < size; ++column) {
        inverse.transform(&plane[column], line.data(), 0, 1, size);
        for (std::uint32_t row = 0; row < size; ++row) plane[std::size_t(row) * size + column] = line[row];
      }
    }
  }
  return [grids, size](std::uint32_t cascade, std::uint32_t column, std::uint32_t row) {
    const Planes& p = (*grids)[cascade];
    const std::size_t e = std::size_t(row) * size + column;
    const auto texel = [&](int f) {
      return glm::dvec4(p[2 * f][e].real(), p[2 * f][e].imag(), p[2 * f + 1][e].real(), p[2 * f + 1][e].imag());
    };
    return FieldSample{texel(0), texel(1), texel(2)};
  };
}

}  // namespace morgana::ocean
