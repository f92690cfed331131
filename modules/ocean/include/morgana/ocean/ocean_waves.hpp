#pragma once
// The moving sea surface on the GPU, every frame (docs/design.md §9.2): the spectrum pass h0 -> h(k, t)
// (ocean_spectrum.comp), the inverse FFT of every cascade and field (GpuFftPasses), and a copy of the result into
// one image the surface pass samples. The mode records are uploaded only when the sea's parameters change.
#include <complex>
#include <cstdint>
#include <vector>

#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/ocean/cascade.hpp"
#include "morgana/ocean/gpu_fft_passes.hpp"

namespace morgana {
class Executor;
}

namespace morgana::ocean {

struct OceanWavesSettings {
  SpectrumParams spectrum;
  std::uint32_t size = 256;          // FFT size, power of two 64..512
  std::uint32_t cascade_count = 3;   // 1..4 (make_cascades)
  double largest_patch_m = 1000;     // patch of cascade 0
  double patch_ratio = 5.3;          // patch_c = largest / ratio^c, [1.5, 8]
  std::uint64_t seed = 1;
  double choppiness = 1;             // λ, [0, 4]; a push constant: changing it uploads nothing
};

// The sea a settings block describes: its spectrum, cascades and h0 per cascade. Throws InputError for parameters
// out of range. OceanWaves::set uploads exactly this; SurfaceQuery evaluates it on the CPU.
struct WaveAmplitudes {
  Spectrum spectrum;
  std::vector<Cascade> cascades;
  std::vector<std::vector<std::complex<double>>> h0;
};
MORGANA_API WaveAmplitudes wave_amplitudes(const OceanWavesSettings& settings);

// What add() gives the surface pass. Image `field`: VK_FORMAT_R32G32B32A32_SFLOAT, size x size, a 2D array of
// 2·cascade_count layers, texel (column, row) = the FFT's sample (column, row) (x along a row); sampled at
// uv = x / patch, whose texel centres lie at (i + ½)/size, so the drawn sea is the FFT's field moved by half a texel
// (+½ patch/size in x and y) — the same in every view and in SurfaceQuery:
//   layer 2c     displacement of cascade c = (λDx, λDy, h, λDxy)   metres
//   layer 2c + 1 slope of cascade c        = (hx, hy, λDxx, λDyy)  dimensionless
// Sample layer l of cascade c at uv = x_world / patch_m[c] with a REPEAT sampler (the field is periodic), sum
// displacement and slope over the cascades (every field is linear in the spectrum), then build the Jacobian and
// the normal from the sums with ocean_jacobian / ocean_surface_normal (shaders/common/ocean_surface.glsl).
struct OceanWavesOutputs {
  // Imported (OceanWaves owns the image; usage SAMPLED | TRANSFER), written by the pass "ocean field image"; read
  // it as VertexSampled / FragmentSampled. Being imported, the ocean passes are never culled.
  graph::ImageHandle field;
  std::uint32_t size = 0;
  std::uint32_t cascade_count = 0;
  std::vector<double> patch_m;  // per cascade
  SlopeVariance total_slope_variance;                // the whole spectrum (gravity and short waves)
  std::vector<SlopeVariance> resolved_slope_variance;  // per cascade, expected value of its FFT grid
  SlopeVariance unresolved_slope_variance;           // total minus the resolved sum: what the BRDF adds
  // The same in the wind's frame (x = downwind, y = across): the spectrum is symmetric about the wind, so these
  // are the principal axes of the slope covariance the surface BRDF needs (world x/y variances lose the cross term).
  std::vector<SlopeVariance> resolved_slope_variance_wind;
  SlopeVariance unresolved_slope_variance_wind;
  double wind_direction_rad = 0;  // downwind, radians from +x towards +y (SpectrumParams)
  std::vector<Cascade> cascades;  // wave-number bands, for the surface's filtering ([Zhang 2015] eqs. 3.8-3.10)
};

class MORGANA_API OceanWaves : NonCopyable {
 public:
  explicit OceanWaves(Context& ctx);
  ~OceanWaves();

  // Builds the cascades and h0 and uploads the mode records when anything but the choppiness changed; returns
  // whether it uploaded. Throws InputError for parameters out of range.
  bool set(const OceanWavesSettings& settings);
  // The same with h0 given per cascade (tests, hosts with their own amplitudes); always uploads.
  void set_amplitudes(const Spectrum& spectrum, const std::vector<Cascade>& cascades,
                      const std::vector<std::vector<std::complex<double>>>& h0, double choppiness);

  // Adds the ocean passes for simulated time t (s, [0, 4.29e9)); call bind() before executing the plan. A second
  // view of the same frame (FrameLoop index) at the same time reads the field the first one computed: no
  // passes (the views' command buffers are submitted in the order they were recorded).
  OceanWavesOutputs add(graph::Graph& g, double time_s);
  // Binds the persistent buffers and the image imported by the last add().
  void bind(Executor& executor) const;
  // Whether the last add() reused a field computed earlier in its frame.
  bool reused_field() const { return reused_; }

  const std::vector<Cascade>& cascades() const { return cascades_; }

 private:
  Context& ctx_;
  GpuFftPasses fft_;
  Pipeline spectrum_pipeline_;
  Buffer modes_;
  std::vector<OceanMode> pending_modes_;  // uploaded by the next graph
  graph::BufferHandle modes_handle_;
  std::vector<Cascade> cascades_;
  double choppiness_ = 1;
  OceanWavesOutputs outputs_;
  // One computed field per frame in flight, for the frame's other views.
  struct FieldSlot {
    Image image;
    std::uint64_t frame = 0, generation = 0;
    double time_s = -1.0;
  };
  std::vector<FieldSlot> fields_;
  std::uint64_t generation_ = 0;  // counts the sea's changes: a field of an older sea is never reused
  graph::ImageHandle field_handle_;
  const FieldSlot* bound_field_ = nullptr;
  bool reused_ = false;
  bool has_settings_ = false;
  OceanWavesSettings settings_;
};

}  // namespace morgana::ocean
