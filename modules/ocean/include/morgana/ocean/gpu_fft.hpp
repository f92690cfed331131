#pragma once
// What the host uploads and pushes for the GPU wave field (shaders/ocean/ocean_spectrum.comp documents the
// buffers and the dispatch sequence), and a CPU emulation in fp32 of the very same passes (same shared GLSL,
// compiled as C++ with real = float) that tests the algorithm and indexing the shaders use.
#include <complex>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "morgana/engine/export.hpp"
#include "morgana/ocean/cascade.hpp"

namespace morgana::ocean {

// --- push constants and buffer records, byte for byte as in the shaders (std430) ---
struct OceanFftPush {
  std::uint32_t size;  // n
  std::uint32_t span;  // product of the radices of the earlier passes (the same on both axes)
};
static_assert(sizeof(OceanFftPush) == 8);

struct OceanSpectrumPush {
  float wavenumber_step[4];  // 2π/patch per cascade, rad/m
  std::uint32_t size;
  std::uint32_t time_whole_s;
  float time_fraction_s;
  float choppiness;
};
static_assert(sizeof(OceanSpectrumPush) == 32);

struct OceanMode {
  float h0_pair[4];  // (h0(k), conj(h0(-k)))
  std::uint32_t turns_fraction_hi;
  std::uint32_t turns_fraction_lo;
  float turns_per_second;
  float unused;
};
static_assert(sizeof(OceanMode) == 32);

// --- the FFT plan ---
// Each pass transforms both axes (an r x r block of points per invocation, ocean_fft_radix.glsl).
struct FftPass {
  std::uint32_t radix;  // selects ocean_fft_r8.comp or ocean_fft_r16.comp
  std::uint32_t span;
  std::uint32_t invocations;  // (n/radix)² per plane; dispatch (ceil(invocations / 64), planes, 1) workgroups
};

struct MORGANA_API FftPlan {
  std::uint32_t size = 0;
  std::vector<std::uint32_t> radices;  // per axis, product = size (64 = 8·8, 128 = 16·8, 256 = 16·16, 512 = 8·8·8)
  std::vector<float> twiddles;         // 2n floats: (cos, sin)(2π q/n), computed in double, rounded to fp32
  std::vector<FftPass> passes() const;  // in the order to dispatch them
  OceanFftPush push(const FftPass& pass) const;
};

// Throws InputError unless size is a power of two in 64..512.
MORGANA_API FftPlan make_fft_plan(std::uint32_t size);

// --- per-cascade records and per-frame push constants ---
// A mode's frequency f = ω(k)/2π as ocean_phase.glsl takes it: frac(f) in 64-bit fixed point (hi, lo) and f.
struct ModeFrequency {
  std::uint32_t turns_fraction_hi;
  std::uint32_t turns_fraction_lo;
  long double turns_per_second;
};
MORGANA_API ModeFrequency mode_frequency(const Spectrum& spectrum, double wavenumber);
// The mode buffer of one cascade (n·n records, FFT order); concatenate the cascades' for one dispatch.
MORGANA_API std::vector<OceanMode> make_mode_records(const Spectrum& spectrum, const Cascade& cascade,
                                                     const std::vector<std::complex<double>>& h0);
// time_s in [0, 4.29e9); up to 4 cascades of one size.
MORGANA_API OceanSpectrumPush make_spectrum_push(const std::vector<Cascade>& cascades, double time_s,
                                                 double choppiness);

// --- fp32 emulation of the shaders ---
// ocean_spectrum.comp: modes (C·n² records) -> planes (2C·n² vec4).
MORGANA_API std::vector<glm::vec4> emulate_spectrum_pass(const std::vector<OceanMode>& modes,
                                                         const OceanSpectrumPush& push, std::uint32_t cascade_count);
// All passes of the plan over `plane_count` planes, ping-ponging with a scratch buffer; the result is in `planes`.
MORGANA_API void emulate_fft(const FftPlan& plan, std::vector<glm::vec4>& planes, std::uint32_t plane_count);
// ocean_phase.glsl as the shader computes it, in turns.
MORGANA_API float emulate_phase_turns(const OceanMode& mode, std::uint32_t time_whole_s, float time_fraction_s);

}  // namespace morgana::ocean
