#include "morgana/ocean/surface_query.hpp"

#include <cmath>
#include <string>

#include <glm/glm.hpp>

#include "common/glsl_cpp.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/ocean/gpu_fft.hpp"
#include "surface_texels.hpp"

namespace morgana::ocean {

namespace {
std::uint32_t wrap(double index, std::uint32_t size) {
  const double wrapped = index - std::floor(index / size) * size;
  return std::uint32_t(wrapped) % size;  // REPEAT
}

void add_weighted(FieldSample& sum, const FieldSample& texel, double weight) {
  sum.displacement += weight * texel.displacement;
  sum.slope += weight * texel.slope;
  sum.rate += weight * texel.rate;
}

void require_finite_points(std::span<const glm::dvec2> points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int axis = 0; axis < 2; ++axis)
      if (!std::isfinite(points[i][axis]))
        throw InputError(std::string(axis == 0 ? "x" : "y") + " (m) of point " + std::to_string(i) + " = " +
                         std::to_string(points[i][axis]) + " must be finite");
}

// Cost model of the two texel methods: the direct sum touches every mode of a cascade at 4 texels per cell the
// inversion visits (~3 cells), the FFT every element of 6 planes per cascade, n log2 n on each axis; both first
// pay the spectra at t. The unit costs are wall times of `morgana bench ocean-query` (default scene: 19 220 modes,
// 2 cascades of 128²) on the shared 2-core machine: direct 3.9 ms per point beyond the spectra, FFT 53 ms for the
// grids; only their ratio matters. The FFT wins from ~8 points per batch on (measured: direct at 3 points 11 ms per
// point against 23 ms, FFT at 10 points 4.4 ms against 5.2 ms).
constexpr double kDirectTexelsPerPoint = 3 * 4;
constexpr double kDirectNsPerModeTexel = 30;    // 6 complex multiply-adds and a root lookup
constexpr double kFftNsPerButterflyPoint = 19;  // kissfft<double>, per element and log2 n, one axis
}  // namespace

FieldSample sample_field(const TexelSource& texels, std::span<const double> patch_m, std::uint32_t size,
                         glm::dvec2 p) {
  FieldSample sum;
  for (std::uint32_t c = 0; c < patch_m.size(); ++c) {
    // The sampler's texel coordinate: uv·n - ½ (texel centres at (i + ½)/n), the 4 texels around it, REPEAT.
    const glm::dvec2 s = p / patch_m[c] * double(size) - 0.5;
    const glm::dvec2 base = glm::floor(s);
    const glm::dvec2 f = s - base;
    const std::uint32_t column0 = wrap(base.x, size), column1 = (column0 + 1) % size;
    const std::uint32_t row0 = wrap(base.y, size), row1 = (row0 + 1) % size;
    add_weighted(sum, texels(c, column0, row0), (1 - f.x) * (1 - f.y));
    add_weighted(sum, texels(c, column1, row0), f.x * (1 - f.y));
    add_weighted(sum, texels(c, column0, row1), (1 - f.x) * f.y);
    add_weighted(sum, texels(c, column1, row1), f.x * f.y);
  }
  return sum;
}

SurfaceSample surface_above(const TexelSource& texels, std::span<const double> patch_m, std::uint32_t size,
                            glm::dvec2 xy) {
  SurfaceSample out;
  glm::dvec2 p = xy;
  FieldSample f;
  for (std::uint32_t step = 0;; ++step) {
    f = sample_field(texels, patch_m, size, p);
    const glm::dvec2 residual = p + glm::dvec2(f.displacement) - xy;
    out.residual_m = glm::length(residual);
    out.iterations = step;
    if (out.residual_m < surface_residual_goal_m || step == surface_max_iterations) break;
    // Newton: the map's Jacobian [[1 + λDxx, λDxy], [λDxy, 1 + λDyy]]; its determinant is ocean_jacobian.
    const double determinant = glsl::ocean_jacobian(f.displacement, f.slope);
    if (determinant > 0.25) {
      const double xx = 1 + f.slope.z, yy = 1 + f.slope.w, xy_term = f.displacement.w;
      p -= glm::dvec2(yy * residual.x - xy_term * residual.y, xx * residual.y - xy_term * residual.x) / determinant;
    } else {
      p -= residual;  // near a fold: the plain fixed-point step p <- xy - λD(p)
    }
  }
  out.grid_point_m = p;
  out.height_m = f.displacement.z;
  out.normal = glm::normalize(glsl::ocean_surface_normal(f.displacement, f.slope));
  out.velocity = glm::dvec3(f.rate);
  return out;
}

SurfaceQuery::SurfaceQuery(const OceanWavesSettings& settings)
    : SurfaceQuery(wave_amplitudes(settings), settings.choppiness) {}

SurfaceQuery::SurfaceQuery(const WaveAmplitudes& sea, double choppiness) : cascades_(sea.cascades) {
  require_range("choppiness", choppiness, 0, 4);
  require_range("cascade count", double(cascades_.size()), 1, 4);
  if (sea.h0.size() != cascades_.size()) throw InputError("SurfaceQuery: one h0 per cascade expected");
  choppiness_ = choppiness;
  const std::uint32_t n = cascades_.front().size;
  for (std::size_t c = 0; c < cascades_.size(); ++c) {
    const Cascade& cascade = cascades_[c];
    const std::vector<std::complex<double>>& h0 = sea.h0[c];
    if (cascade.size != n) throw InputError("cascades: all cascades must have the same size");
    if (h0.size() != std::size_t(n) * n) throw InputError("SurfaceQuery: h0 does not match the cascade's size");
    patch_m_.push_back(cascade.patch_m);
    std::vector<Mode>& modes = modes_.emplace_back();
    for (std::uint32_t row = 0; row < n; ++row)
      for (std::uint32_t column = 0; column < n; ++column) {
        const std::uint32_t element = row * n + column;
        const std::complex<double> forward = h0[element];
        const std::complex<double> backward = std::conj(h0[std::size_t((n - row) % n) * n + (n - column) % n]);
        if (forward == 0.0 && backward == 0.0) continue;
        const ModeFrequency f = mode_frequency(sea.spectrum, cascade.wavenumber(column, row));
        modes.push_back({column, row, glsl::ocean_wave_vector(element, n, cascade.wavenumber_step()),
                         glm::dvec4(forward.real(), forward.imag(), backward.real(), backward.imag()),
                         f.turns_fraction_hi, f.turns_fraction_lo, double(f.turns_per_second)});
      }
  }
}

std::size_t SurfaceQuery::mode_count() const {
  std::size_t count = 0;
  for (const std::vector<Mode>& modes : modes_) count += modes.size();
  return count;
}

TexelMethod SurfaceQuery::choose(std::size_t point_count) const {
  const double n = cascades_.front().size;
  const double direct_ns = double(point_count) * kDirectTexelsPerPoint * double(mode_count()) * kDirectNsPerModeTexel;
  const double fft_ns = double(cascades_.size()) * 6 * 2 * n * n * std::log2(n) * kFftNsPerButterflyPoint;
  return direct_ns < fft_ns ? TexelMethod::direct_sum : TexelMethod::fft;
}

TexelSource SurfaceQuery::texels(const char* api, std::span<const glm::dvec2> points, std::size_t out_size, double t,
                                 TexelMethod method) const {
  if (out_size != points.size())
    throw InputError(std::string("SurfaceQuery::") + api + ": out must hold one sample per point");
  require_finite_points(points);
  require_range("t (s)", t, 0, 4.29e9);
  if (mode_count() == 0) return [](std::uint32_t, std::uint32_t, std::uint32_t) { return FieldSample{}; };
  if (method == TexelMethod::automatic) method = choose(points.size());
  const std::uint32_t n = cascades_.front().size;
  std::vector<std::vector<FieldSample>> spectra = mode_spectra(modes_, t, choppiness_);
  if (method == TexelMethod::fft) return fft_texels(modes_, spectra, n);
  return direct_sum_texels(modes_, std::move(spectra), n);
}

void SurfaceQuery::query(std::span<const glm::dvec2> xy, double t, std::span<SurfaceSample> out,
                         TexelMethod method) const {
  const TexelSource source = texels("query", xy, out.size(), t, method);
  for (std::size_t i = 0; i < xy.size(); ++i) out[i] = surface_above(source, patch_m_, cascades_.front().size, xy[i]);
}

SurfaceSample SurfaceQuery::query(glm::dvec2 xy, double t, TexelMethod method) const {
  SurfaceSample out;
  query({&xy, 1}, t, {&out, 1}, method);
  return out;
}

void SurfaceQuery::field(std::span<const glm::dvec2> p, double t, std::span<FieldSample> out,
                         TexelMethod method) const {
  const TexelSource source = texels("field", p, out.size(), t, method);
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = sample_field(source, patch_m_, cascades_.front().size, p[i]);
}

}  // namespace morgana::ocean
