#include "morgana/testkit/wave_field.hpp"

#include <fftw3.h>

#include <cmath>

#include "common/glsl_cpp.hpp"
#include "morgana/engine/error.hpp"

namespace morgana::ocean {

double WaveField::jacobian(std::size_t texel) const { return glsl::ocean_jacobian(displacement[texel], slope[texel]); }

std::vector<glm::dvec4> spectrum_planes(const Spectrum& spectrum, const Cascade& cascade,
                                        const std::vector<std::complex<double>>& h0, double time_s,
                                        double choppiness) {
  require_range("time (s)", time_s, 0, 4.29e9);
  require_range("choppiness", choppiness, 0, 4);
  const std::uint32_t n = cascade.size;
  const std::size_t elements = std::size_t(n) * n;
  if (h0.size() != elements) throw Error("spectrum_planes: h0 does not match the cascade's size");
  std::vector<glm::dvec4> planes(2 * elements);
  for (std::uint32_t row = 0; row < n; ++row)
    for (std::uint32_t column = 0; column < n; ++column) {
      const std::size_t element = std::size_t(row) * n + column;
      const std::complex<double> forward = h0[element];
      const std::complex<double> backward = std::conj(h0[std::size_t((n - row) % n) * n + (n - column) % n]);
      if (forward == 0.0 && backward == 0.0) continue;
      const glm::dvec2 k = glsl::ocean_wave_vector(std::uint32_t(element), n, cascade.wavenumber_step());
      // ω·t reduced mod 2π in double (docs/design.md §9.3), then the shared formula.
      const double phase = std::fmod(spectrum.angular_frequency(cascade.wavenumber(column, row)) * time_s, 2 * pi);
      glsl::ocean_wave_planes(glm::dvec4(forward.real(), forward.imag(), backward.real(), backward.imag()),
                              glm::dvec2(std::cos(phase), std::sin(phase)), k, choppiness, planes[element],
                              planes[elements + element]);
    }
  return planes;
}

void inverse_fft_planes(std::vector<glm::dvec4>& planes, std::uint32_t size, std::uint32_t plane_count) {
  const std::size_t elements = std::size_t(size) * size;
  if (planes.size() != plane_count * elements) throw Error("inverse_fft_planes: buffer does not match its size");
  // Each vec4 is two complex values: field (plane, c) is a stride-2 complex array starting at 2·plane·n² + c.
  auto* data = reinterpret_cast<fftw_complex*>(planes.data());
  const int dims[2] = {int(size), int(size)};
  for (std::uint32_t plane = 0; plane < plane_count; ++plane) {
    fftw_complex* first = data + 2 * plane * elements;
    fftw_plan fft = fftw_plan_many_dft(2, dims, 2, first, nullptr, 2, 1, first, nullptr, 2, 1, FFTW_BACKWARD,
                                       FFTW_ESTIMATE);
    fftw_execute(fft);
    fftw_destroy_plan(fft);
  }
}

TexelSource field_texels(const std::vector<WaveField>& cascades) {
  return [&cascades](std::uint32_t c, std::uint32_t column, std::uint32_t row) {
    const std::size_t e = std::size_t(row) * cascades[c].size + column;
    return FieldSample{cascades[c].displacement[e], cascades[c].slope[e], glm::dvec4(0)};
  };
}

WaveField compute_wave_field(const Spectrum& spectrum, const Cascade& cascade,
                             const std::vector<std::complex<double>>& h0, double time_s, double choppiness) {
  std::vector<glm::dvec4> planes = spectrum_planes(spectrum, cascade, h0, time_s, choppiness);
  inverse_fft_planes(planes, cascade.size, 2);
  const std::size_t elements = std::size_t(cascade.size) * cascade.size;
  WaveField field;
  field.size = cascade.size;
  field.patch_m = cascade.patch_m;
  field.displacement.assign(planes.begin(), planes.begin() + elements);
  field.slope.assign(planes.begin() + elements, planes.end());
  return field;
}

}  // namespace morgana::ocean
