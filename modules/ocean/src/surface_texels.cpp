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
std::vector<std::complex<double>> unit_roots(std::uint32_t n) {
  std::vector<std::complex<double>> roots(n);
  for (std::uint32_t q = 0; q < n; ++q) roots[q] = std::polar(1.0, 2 * pi * double(q) / double(n));
  return roots;
}

// A mode's spectra as 6 complex values: (displacement, slope, rate) × (xy, zw) halves.
constexpr int kComplexPerMode = 6;
std::vector<std::complex<double>> flatten(const std::vector<FieldSample>& spectra) {
  std::vector<std::complex<double>> flat;
  flat.reserve(spectra.size() * kComplexPerMode);
  for (const FieldSample& s : spectra)
    for (const glm::dvec4* v : {&s.displacement, &s.slope, &s.rate}) {
      flat.emplace_back(v->x, v->y);
      flat.emplace_back(v->z, v->w);
    }
  return flat;
}

FieldSample unflatten(const std::complex<double>* c) {
  const auto field = [&](int f) {
    return glm::dvec4(c[2 * f].real(), c[2 * f].imag(), c[2 * f + 1].real(), c[2 * f + 1].imag());
  };
  return {field(0), field(1), field(2)};
}
}  // namespace

TexelSource direct_sum_texels(const CascadeModes& modes, std::vector<std::vector<FieldSample>> spectra,
                              std::uint32_t size) {
  struct State {
    const CascadeModes* modes;
    std::vector<std::vector<std::complex<double>>> spectra;  // per cascade, kComplexPerMode per mode
    std::vector<std::complex<double>> roots;                 // e^{2πi q/n}
    std::unordered_map<std::uint64_t, FieldSample> texels;   // the inversion revisits texels: each is summed once
  };
  auto state = std::make_shared<State>(State{&modes, {}, unit_roots(size), {}});
  for (const std::vector<FieldSample>& cascade : spectra) state->spectra.push_back(flatten(cascade));
  return [state, mask = size - 1](std::uint32_t cascade, std::uint32_t column, std::uint32_t row) {
    const auto key = [cascade](std::uint32_t x, std::uint32_t y) {
      return (std::uint64_t(cascade) << 40) | (std::uint64_t(y) << 20) | x;
    };
    if (auto found = state->texels.find(key(column, row)); found != state->texels.end()) return found->second;
    // sample_field asks the cell's first corner first: sum the 2×2 block from there in one pass over the modes.
    const std::uint32_t columns[2] = {column, (column + 1) & mask}, rows[2] = {row, (row + 1) & mask};
    const std::vector<SurfaceQuery::Mode>& cascade_modes = (*state->modes)[cascade];
    const std::complex<double>* spectrum = state->spectra[cascade].data();
    std::complex<double> sums[4][kComplexPerMode] = {};
    for (std::size_t m = 0; m < cascade_modes.size(); ++m, spectrum += kComplexPerMode) {
      const std::uint32_t kx = cascade_modes[m].column, ky = cascade_modes[m].row;
      for (int corner = 0; corner < 4; ++corner) {
        // e^{+2πi (kx·column + ky·row)/n}: an FFT index is its signed index mod n.
        const std::complex<double> e = state->roots[(kx * columns[corner & 1] + ky * rows[corner >> 1]) & mask];
        for (int j = 0; j < kComplexPerMode; ++j)  // written out: no NaN-recovery call of operator*
          sums[corner][j] += std::complex<double>(spectrum[j].real() * e.real() - spectrum[j].imag() * e.imag(),
                                                  spectrum[j].real() * e.imag() + spectrum[j].imag() * e.real());
      }
    }
    for (int corner = 0; corner < 4; ++corner)
      state->texels.try_emplace(key(columns[corner & 1], rows[corner >> 1]), unflatten(sums[corner]));
    return state->texels.at(key(column, row));
  };
}

TexelSource fft_texels(const CascadeModes& modes, const std::vector<std::vector<FieldSample>>& spectra,
                       std::uint32_t size) {
  using Plane = std::vector<std::complex<double>>;
  using Planes = std::array<Plane, kComplexPerMode>;
  const std::size_t elements = std::size_t(size) * size;
  auto grids = std::make_shared<std::vector<Planes>>(modes.size());
  const kissfft<double> inverse(size, true);  // y = Σ x e^{+2πi jq/n}, unnormalised
  Plane line(size);
  for (std::size_t c = 0; c < modes.size(); ++c) {
    Planes& planes = (*grids)[c];
    for (Plane& plane : planes) plane.assign(elements, 0.0);
    const std::vector<std::complex<double>> flat = flatten(spectra[c]);
    std::vector<bool> row_used(size, false);
    for (std::size_t m = 0; m < modes[c].size(); ++m) {
      const std::size_t e = std::size_t(modes[c][m].row) * size + modes[c][m].column;
      row_used[modes[c][m].row] = true;
      for (int j = 0; j < kComplexPerMode; ++j) planes[j][e] = flat[m * kComplexPerMode + j];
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
    std::complex<double> texel[kComplexPerMode];
    for (int j = 0; j < kComplexPerMode; ++j) texel[j] = p[j][e];
    return unflatten(texel);
  };
}

}  // namespace morgana::ocean
