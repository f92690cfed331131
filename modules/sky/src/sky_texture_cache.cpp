#include "morgana/sky/sky_texture_cache.hpp"

#include <cstring>

namespace morgana::sky {
namespace {
constexpr uint64_t kReaders = graph::kStageVertexShader | graph::kStageFragmentShader | graph::kStageComputeShader;
// Held: sampled by the last frame's readers, as every frame leaves it.
constexpr graph::ImportState kHeld{uint32_t(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL), kReaders,
                                   graph::kAccessShaderSampledRead};
// Rewritten: every texel is, so the old contents are discarded, after the last frame's reads.
constexpr graph::ImportState kStale{graph::kLayoutUndefined, kReaders, graph::kAccessNone};
}  // namespace

SkyTextureCache::SkyTextureCache(Context& ctx, SkyTexturePass& pass) : ctx_(ctx), pass_(pass) {
  texture_ = create_image(ctx, {{kSkyTextureWidth, kSkyTextureHeight},
                                kSkyTextureFormat,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT});
}

SkyTextureCache::~SkyTextureCache() { destroy(ctx_, texture_); }

graph::ImageHandle SkyTextureCache::add(graph::Graph& graph, const CookedSky& sky) {
  const SkyTexturePush push = sky_texture_push(sky);
  rewritten_ = !held_ || std::memcmp(&*held_, &push, sizeof push) != 0;
  const graph::ImageDesc desc{kSkyTextureWidth, kSkyTextureHeight, uint32_t(kSkyTextureFormat)};
  handle_ = graph.import_image("sky_texture", desc, rewritten_ ? kStale : kHeld, kHeld);
  if (!rewritten_) return handle_;
  // Held from when the pass is recorded: a graph given up before that (an error later in the frame) rewrites it
  // the next time.
  held_.reset();
  return pass_.write(graph, handle_, sky, [this, push] { held_ = push; });
}

void SkyTextureCache::bind(Executor& executor) const { executor.bind(handle_, texture_.ref); }

}  // namespace morgana::sky
