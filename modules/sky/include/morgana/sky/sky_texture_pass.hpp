#pragma once
// The GPU pass that writes the hemispherical sky radiance texture (shaders/sky/sky_texture.comp) into the render
// graph every frame. Other passes read the returned handle (Use::FragmentSampled / VertexSampled / ComputeSampled)
// with sampler() and sample it with sample_sky() from shaders/common/sky_texture.glsl.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>

#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/sky/sky_texture.hpp"

namespace morgana::sky {

inline constexpr VkFormat kSkyTextureFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

class MORGANA_API SkyTexturePass : NonCopyable {
 public:
  explicit SkyTexturePass(Context& ctx);
  ~SkyTexturePass();

  // Declares the compute pass "sky_texture" writing a transient width x height RGBA16F texture "sky_texture" of the
  // sky `sky`, and returns the written version. Cheap enough to call every frame: it copies the 128 bytes of push
  // constants into the pass (cooking the sky on the CPU takes microseconds: `morgana bench sky`). The pass is culled
  // when nothing reads the handle. Throws InputError for width or height outside [2, 4096].
  graph::ImageHandle add(graph::Graph& graph, const CookedSky& sky, std::uint32_t width = kSkyTextureWidth,
                         std::uint32_t height = kSkyTextureHeight);
  // The same pass writing `target` (an RGBA16F image of any size >= 2 x 2, e.g. an import); returns its new version.
  // `recorded`, if given, runs when the pass has been recorded.
  graph::ImageHandle write(graph::Graph& graph, graph::ImageHandle target, const CookedSky& sky,
                           std::function<void()> recorded = {});

  // Linear filtering, clamp to edge: what sample_sky() expects (the texel centres on the map's edges are exact).
  VkSampler sampler() const { return sampler_; }

 private:
  Context& ctx_;
  Pipeline pipeline_;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace morgana::sky
