#pragma once
// A persistent sky texture that the sky_texture pass rewrites only when the sky changes (a new turbidity, albedo
// or sun elevation): a still scene pays for it once. Frames in flight that still sample the old texture are
// ordered before the rewrite by the import's barrier (same queue).
#include <optional>

#include "morgana/engine/executor.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/sky/sky_texture_pass.hpp"

namespace morgana::sky {

class MORGANA_API SkyTextureCache : NonCopyable {
 public:
  SkyTextureCache(Context& ctx, SkyTexturePass& pass);
  ~SkyTextureCache();

  // Imports the texture (kSkyTextureWidth x kSkyTextureHeight) and, when `sky` differs from what it holds, adds
  // the pass that rewrites it. Readers use the returned handle as SkyTexturePass::add's. Call bind() on the
  // executor that runs the graph.
  graph::ImageHandle add(graph::Graph& graph, const CookedSky& sky);
  void bind(Executor& executor) const;
  // Whether the last add() rewrote the texture.
  bool rewritten() const { return rewritten_; }

 private:
  Context& ctx_;
  SkyTexturePass& pass_;
  Image texture_{};
  std::optional<SkyTexturePush> held_;
  graph::ImageHandle handle_{};
  bool rewritten_ = false;
};

}  // namespace morgana::sky
