#pragma once
// The GPU inverse 2D FFT as render-graph compute passes (shaders/ocean/ocean_fft_r{8,16}.comp, plan from
// make_fft_plan): planes of n x n vec4 (two complex values each) are transformed from buffer A, ping-ponging
// with buffer B. A and B are persistent (the passes read them as storage texel buffers, a usage
// render-graph transients lack) and imported into each frame's graph, like the twiddle table.
#include <cstdint>
#include <vector>

#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/ocean/gpu_fft.hpp"

namespace morgana {
class Executor;
}

namespace morgana::ocean {

class MORGANA_API GpuFftPasses : NonCopyable {
 public:
  explicit GpuFftPasses(Context& ctx);
  ~GpuFftPasses();

  // Size n (64..512) and planes per transform; when they change, the next graph uploads new twiddles (the old ones
  // go once the frames in flight have completed); returns whether anything changed.
  bool configure(std::uint32_t size, std::uint32_t plane_count);
  const FftPlan& plan() const { return plan_; }

  // Declares A and B (vec4[plane_count][n²], transients with a storage texel view) and imports the twiddles: write
  // the spectra into the handle returned, then add().
  graph::BufferHandle import_planes(graph::Graph& g);
  // Adds one compute pass per FFT pass ("ocean fft r<radix> span <m>") over `planes` (A, written) and
  // returns the final version of the buffer that holds the result (A or B). Call bind() before executing the plan.
  graph::BufferHandle add(graph::Graph& g, graph::BufferHandle planes);
  // Binds the twiddles imported by the last import_planes() (the executor forgets bindings after each execute).
  void bind(Executor& executor) const;

 private:
  void release_later();

  Context& ctx_;
  Pipeline radix8_;
  Pipeline radix16_;
  FftPlan plan_;
  std::uint32_t plane_count_ = 0;
  Buffer twiddles_;
  std::vector<float> pending_twiddles_;  // uploaded by the next graph's first FFT pass
  graph::BufferHandle twiddles_handle_, planes_handles_[2];
};

}  // namespace morgana::ocean
