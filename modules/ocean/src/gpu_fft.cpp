#include "morgana/ocean/gpu_fft.hpp"

#include <array>
#include <bit>
#include <cmath>

#include "common/glsl_cpp.hpp"
#include "morgana/engine/error.hpp"

namespace morgana::ocean {
namespace {
constexpr long double pi_long = 3.14159265358979323846264338327950288L;
}  // namespace

std::vector<FftPass> FftPlan::passes() const {
  std::vector<FftPass> list;
  std::uint32_t span = 1;
  for (std::uint32_t radix : radices) {
    list.push_back({radix, span, (size / radix) * (size / radix)});
    span *= radix;
  }
  return list;
}

OceanFftPush FftPlan::push(const FftPass& pass) const {
  return {size, pass.span};
}

FftPlan make_fft_plan(std::uint32_t size) {
  require_fft_size("size", size);
  FftPlan plan;
  plan.size = size;
  // Fewest passes over memory (docs/design.md §13) with radices 8 and 16 only: ceil(log2 n / 4) passes (each on both
  // axes), the bits shared out as evenly as possible (64 = 8·8, 128 = 16·8, 256 = 16·16, 512 = 8·8·8).
  const int bits = std::countr_zero(size);
  const int pass_count = (bits + 3) / 4;
  for (int p = 0; p < pass_count; ++p) plan.radices.push_back(1u << (bits / pass_count + (p < bits % pass_count)));
  plan.twiddles.resize(2 * std::size_t(size));
  for (std::uint32_t q = 0; q < size; ++q) {
    const double angle = 2 * pi * double(q) / double(size);
    plan.twiddles[2 * q] = float(std::cos(angle));
    plan.twiddles[2 * q + 1] = float(std::sin(angle));
  }
  return plan;
}

ModeFrequency mode_frequency(const Spectrum& spectrum, double wavenumber) {
  // The division is in long double: a double f would be off by f·2^-53, which after 4e9 s at 24 turns/s is 1e-5
  // turns.
  const long double turns_per_second = (long double)spectrum.angular_frequency(wavenumber) / (2 * pi_long);
  const long double fraction_scaled = (turns_per_second - std::floor(turns_per_second)) * 0x1.0p32L;
  const long double hi = std::floor(fraction_scaled);
  return {std::uint32_t(hi), std::uint32_t(std::floor((fraction_scaled - hi) * 0x1.0p32)), turns_per_second};
}

std::vector<OceanMode> make_mode_records(const Spectrum& spectrum, const Cascade& cascade,
                                         const std::vector<std::complex<double>>& h0) {
  const std::uint32_t n = cascade.size;
  if (h0.size() != std::size_t(n) * n) throw Error("make_mode_records: h0 does not match the cascade's size");
  std::vector<OceanMode> modes(h0.size());
  for (std::uint32_t row = 0; row < n; ++row)
    for (std::uint32_t column = 0; column < n; ++column) {
      const std::size_t element = std::size_t(row) * n + column;
      const std::complex<double> forward = h0[element];
      const std::complex<double> backward = std::conj(h0[std::size_t((n - row) % n) * n + (n - column) % n]);
      const ModeFrequency f = mode_frequency(spectrum, cascade.wavenumber(column, row));
      modes[element] = {
          {float(forward.real()), float(forward.imag()), float(backward.real()), float(backward.imag())},
          f.turns_fraction_hi, f.turns_fraction_lo, float(f.turns_per_second), 0.0f};
    }
  return modes;
}

OceanSpectrumPush make_spectrum_push(const std::vector<Cascade>& cascades, double time_s, double choppiness) {
  require_range("cascade count", double(cascades.size()), 1, 4);
  require_range("time (s)", time_s, 0, 4.29e9);
  require_range("choppiness", choppiness, 0, 4);
  OceanSpectrumPush push{};
  push.size = cascades.front().size;
  for (std::size_t c = 0; c < cascades.size(); ++c) {
    if (cascades[c].size != push.size) throw InputError("cascades: all cascades must have the same size");
    push.wavenumber_step[c] = float(cascades[c].wavenumber_step());
  }
  const double whole = std::floor(time_s);
  push.time_whole_s = std::uint32_t(whole);
  push.time_fraction_s = float(time_s - whole);
  push.choppiness = float(choppiness);
  return push;
}

float emulate_phase_turns(const OceanMode& mode, std::uint32_t time_whole_s, float time_fraction_s) {
  return glsl_f32::ocean_phase_turns(mode.turns_fraction_hi, mode.turns_fraction_lo, mode.turns_per_second,
                                     time_whole_s, time_fraction_s);
}

std::vector<glm::vec4> emulate_spectrum_pass(const std::vector<OceanMode>& modes, const OceanSpectrumPush& push,
                                             std::uint32_t cascade_count) {
  const std::size_t elements = std::size_t(push.size) * push.size;
  if (modes.size() != cascade_count * elements) throw Error("emulate_spectrum_pass: mode buffer size mismatch");
  std::vector<glm::vec4> planes(2 * modes.size());
  for (std::uint32_t cascade = 0; cascade < cascade_count; ++cascade)
    for (std::size_t element = 0; element < elements; ++element) {
      const OceanMode& mode = modes[cascade * elements + element];
      const float turns = emulate_phase_turns(mode, push.time_whole_s, push.time_fraction_s);
      const glm::vec2 k =
          glsl_f32::ocean_wave_vector(std::uint32_t(element), push.size, push.wavenumber_step[cascade]);
      const glm::vec4 h0_pair(mode.h0_pair[0], mode.h0_pair[1], mode.h0_pair[2], mode.h0_pair[3]);
      glsl_f32::ocean_wave_planes(h0_pair, glsl_f32::ocean_phase_rotation(turns), k, push.choppiness,
                                  planes[2 * cascade * elements + element],
                                  planes[(2 * cascade + 1) * elements + element]);
    }
  return planes;
}

namespace {
// The r-point DFT of a[base + p·stride], p < r (OCEAN_DFT of ocean_fft_pass.glsl).
template <std::uint32_t radix>
void dft(std::array<glm::vec4, radix * radix>& a, std::size_t base, std::size_t stride) {
  const auto at = [&](std::size_t p) -> glm::vec4& { return a[base + p * stride]; };
  if constexpr (radix == 16)
    glsl_f32::ocean_dft16(at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7), at(8), at(9), at(10), at(11),
                          at(12), at(13), at(14), at(15));
  else
    glsl_f32::ocean_dft8(at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7));
}

// One dispatch of ocean_fft_pass.glsl: the loop over invocations is the shader's main().
template <std::uint32_t radix>
void emulate_pass(const FftPlan& plan, const OceanFftPush& pc, std::uint32_t plane_count,
                  const std::vector<glm::vec4>& source, std::vector<glm::vec4>& destination) {
  using namespace glsl_f32;
  const uint butterflies_per_line = pc.size / radix;
  const std::size_t plane_elements = std::size_t(pc.size) * pc.size;
  const auto twiddle = [&](uint k, uint p) {
    const uint q = ocean_fft_twiddle_index(k, p, pc.span, radix, pc.size);
    return glm::vec2(plan.twiddles[2 * q], plan.twiddles[2 * q + 1]);
  };
  for (uint invocation = 0; invocation < butterflies_per_line * butterflies_per_line; ++invocation) {
    const uint butterfly_x = invocation % butterflies_per_line, butterfly_y = invocation / butterflies_per_line;
    const uint kx = butterfly_x % pc.span, ky = butterfly_y % pc.span;
    const uint output_x = ocean_fft_output_position(butterfly_x, kx, radix);
    const uint output_y = ocean_fft_output_position(butterfly_y, ky, radix);
    for (uint plane = 0; plane < plane_count; ++plane) {
      const std::size_t base = plane * plane_elements;
      std::array<glm::vec4, radix * radix> a;
      for (uint q = 0; q < radix; ++q)
        for (uint p = 0; p < radix; ++p)
          a[q * radix + p] = source[base + ocean_fft_element(butterfly_x + p * butterflies_per_line,
                                                             butterfly_y + q * butterflies_per_line, pc.size)];
      for (uint q = 0; q < radix; ++q)
        for (uint p = 1; p < radix; ++p) a[q * radix + p] = ocean_rotate(a[q * radix + p], twiddle(kx, p));
      for (uint q = 0; q < radix; ++q) dft<radix>(a, q * radix, 1);
      for (uint q = 1; q < radix; ++q)
        for (uint p = 0; p < radix; ++p) a[q * radix + p] = ocean_rotate(a[q * radix + p], twiddle(ky, q));
      for (uint p = 0; p < radix; ++p) dft<radix>(a, p, radix);
      for (uint q = 0; q < radix; ++q)
        for (uint p = 0; p < radix; ++p)
          destination[base + ocean_fft_element(output_x + p * pc.span, output_y + q * pc.span, pc.size)] =
              a[q * radix + p];
    }
  }
}
}  // namespace

void emulate_fft(const FftPlan& plan, std::vector<glm::vec4>& planes, std::uint32_t plane_count) {
  if (planes.size() != plane_count * std::size_t(plan.size) * plan.size)
    throw Error("emulate_fft: buffer does not match the plan's size");
  std::vector<glm::vec4> scratch(planes.size());
  for (const FftPass& pass : plan.passes()) {
    const OceanFftPush pc = plan.push(pass);
    if (pass.radix == 16)
      emulate_pass<16>(plan, pc, plane_count, planes, scratch);
    else
      emulate_pass<8>(plan, pc, plane_count, planes, scratch);
    planes.swap(scratch);
  }
}

}  // namespace morgana::ocean
