#pragma once
// Renders the sky + sun passes offline into a linear RGBA float image (tests, `morgana sun`, `morgana bench sun`).
// The sky texture is filled on the CPU from the sky module's reference (sky::sky_texture_texel) and imported.
#include <cstdint>
#include <string>
#include <vector>

#include "morgana/atmosphere/refraction_table_gpu.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/engine/timing.hpp"
#include "morgana/sky/hosek_wilkie.hpp"
#include "morgana/sun/sun_pass.hpp"
#include "morgana/testkit/readback.hpp"

namespace morgana::sun {

struct OfflineFrame {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;                   // linear, rows top to bottom; alpha: 1 sky, 0 sea
  std::vector<std::string> executed_passes;
};

class OfflineRenderer : NonCopyable {
 public:
  OfflineRenderer(Context& ctx, uint32_t width, uint32_t height);
  ~OfflineRenderer();

  void set_sky(const sky::CookedSky& sky);  // uploads the sky texture (256 x 128 RGBA16F)
  // With a timer, each pass is timed under its name; `readback` false skips the copy (benchmarks).
  OfflineFrame render(SunPass& pass, const SunFrame& frame, GpuTimer* timer = nullptr, bool readback = true);

 private:
  Context& ctx_;
  uint32_t width_, height_;
  Image sky_{}, target_{};
  testkit::Readback readback_;
  VkSampler sampler_ = VK_NULL_HANDLE;
  atmosphere::RefractionTableGpu tables_;
};

// A linear image for eyes: per channel log(1 + x k) / log(1 + max k), k = 1000 / max (three decades, so the sky
// and the sun's coloured rims both show), sRGB-encoded, alpha 255; sea pixels (alpha 0) at 35% so the sea horizon shows.
std::vector<uint8_t> log_display(const std::vector<float>& rgba);

}  // namespace morgana::sun
