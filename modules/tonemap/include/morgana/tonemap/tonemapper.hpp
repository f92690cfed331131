#pragma once
// The tone-mapping passes of a frame, added to a render graph the caller owns (docs/design.md §3):
//   tonemap_meter   (compute)  reads hdr (sampled, a 1/16 grid) -> partial sums (transient buffer)
//   tonemap_expose  (compute)  partials + persistent exposure state -> exposure state (non-finite count zeroed)
//   tonemap         (graphics) hdr (sampled) + exposure state -> target (colour attachment); adds each non-finite
//                              HDR pixel to the state's count (needs fragmentStoresAndAtomics, which
//                              Context::create enables and HostInit asks for)
// Pipelines are created once per (target format, operator, output, upscale, dither) and kept; the exposure state (adapted
// luminance, statistics) persists across frames in a small host-visible buffer owned by the Tonemapper.
#include <cstdint>
#include <vector>

#include "morgana/engine/context.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/tonemap/glare.hpp"
#include "morgana/tonemap/settings.hpp"

namespace morgana::tonemap {

// What the last executed frame measured and used; read it after that frame's submission has completed.
struct Stats {
  uint64_t nonfinite_pixels = 0;          // Inf/NaN pixels in the HDR input, all counted (written black or magenta)
  uint64_t finite_pixels = 0;             // the others
  // The log-average is over the finite pixels of the meter's grid, every 4th pixel in x and y
  // (reference.hpp: meter_grid).
  double log_average_luminance = 0.0;     // this frame's, cd/m^2 (Reinhard et al. 2002, eq. 1)
  double adapted_luminance = 0.0;         // after temporal adaptation, cd/m^2
  double ev100 = 0.0;                     // the EV100 the frame was exposed with (auto: the meter's reading)
  double exposure = 0.0;                  // per cd/m^2: 1 / (1.2 * 2^ev100) manual, 0.18 / metered auto
  bool clamped_to_min = false;            // auto exposure wanted less than ev_min / more than ev_max
  bool clamped_to_max = false;
};

class MORGANA_API Tonemapper : NonCopyable {
 public:
  explicit Tonemapper(Context& ctx);
  ~Tonemapper();

  // Imports the persistent exposure state into `graph` and binds it in `executor` for its next execute().
  graph::BufferHandle import_state(graph::Graph& graph, Executor& executor);

  // Adds tonemap_meter and tonemap_expose. `hdr` is linear RGB(A) in the sky model's radiance units, sampled;
  // frame_seconds is the time since the previous frame (the adaptation step). Returns the state's new version.
  graph::BufferHandle add_luminance_pass(graph::Graph& graph, graph::ImageHandle hdr, graph::BufferHandle state,
                                         const Settings& settings, double frame_seconds);

  // Adds the full-screen pass writing `target` (any colour-attachment format; *_SRGB formats are encoded by the
  // hardware, others by the shader; scRGB output needs a float target, HDR10 a 10-bit UNORM one). `hdr` has the target's extent (each pixel fetched) or is smaller in either
  // axis (a render scale below 1: sampled bilinearly at the target pixel's centre); larger is an error. Returns
  // the target's new version; the state's count of non-finite HDR pixels is complete when it has run.
  graph::ImageHandle add_tonemap_pass(graph::Graph& graph, graph::ImageHandle hdr, graph::ImageHandle target,
                                      graph::BufferHandle state, const Settings& settings);

  // All of the above, in order.
  graph::ImageHandle add_passes(graph::Graph& graph, Executor& executor, graph::ImageHandle hdr,
                                graph::ImageHandle target, const Settings& settings, double frame_seconds);

  // The next frame adapts from scratch (its adapted luminance is its own measurement). The first frame does.
  void reset_adaptation() { history_valid_ = false; }

  Stats stats() const;

 private:
  // The display pass's specialization (tonemap_display.frag's constant_ids): one pipeline per variant, created
  // on first use.
  struct DisplayVariant {
    VkFormat format;
    Operator op;
    Output output;
    bool upscale;
    bool dither;
    bool glare;
    bool white_balance;  // the matrix is not the identity
    bool operator==(const DisplayVariant&) const = default;
  };
  const Pipeline& display_pipeline(const DisplayVariant& variant);
  // The glare chain (glare.hpp) of `hdr`; returns its sum at half size.
  graph::ImageHandle add_glare_passes(graph::Graph& graph, graph::ImageHandle hdr, const GlareKernel& kernel);

  Context& ctx_;
  Pipeline meter_;
  Pipeline expose_;
  Pipeline glare_down_, glare_up_;
  struct DisplayPipeline {
    DisplayVariant variant;
    Pipeline pipeline;
  };
  std::vector<DisplayPipeline> display_;
  VkSampler nearest_ = VK_NULL_HANDLE;
  VkSampler linear_ = VK_NULL_HANDLE;
  Buffer state_;
  bool history_valid_ = false;
  double luminance_scale_ = 1.0;  // the last luminance pass's: the state's scale over it is Stats::exposure
};

}  // namespace morgana::tonemap
