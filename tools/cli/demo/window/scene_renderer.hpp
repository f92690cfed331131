#pragma once
// Everything the demo asks of morgana's Renderer, in one file (docs/integration.md §7, "Frames in flight"): the
// options of a real-time host, the scene, the two views a frame may have (the tone-mapped picture in the swapchain
// image, linear radiance for an EXR capture), the count of completed frames, the pass times and the teardown.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "morgana/engine/frame_loop.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/engine/timing.hpp"
#include "morgana/scene/scene.hpp"

namespace morgana {
class Context;
namespace scene {
class Renderer;
}
}  // namespace morgana

namespace morgana::demo {

// How the host uses the image next: morgana leaves it in `layout` with a barrier to `stage`/`access`.
struct NextUse {
  VkImageLayout layout;
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
};

class SceneRenderer : NonCopyable {
 public:
  SceneRenderer(Context& ctx, uint32_t frames_in_flight);
  // The teardown contract: the host has waited for every frame it submitted, `frames_submitted` of them.
  void finish(uint64_t frames_submitted);
  ~SceneRenderer();  // after finish()

  // Throws InputError naming the key (the scene stays the previous one).
  void set_scene(const scene::Scene& scene);
  // The tone-mapped picture of frame `frame` into `image` (a swapchain image; its contents are discarded). With
  // `time`, per-pass timestamps.
  void record_picture(VkCommandBuffer cmd, const ImageRef& image, const NextUse& next, const FrameInfo& frame, bool time);
  // Linear radiance of the same frame into `image` (a float format), left in TRANSFER_SRC_OPTIMAL for a copy.
  void record_radiance(VkCommandBuffer cmd, const ImageRef& image, const FrameInfo& frame);
  // Frames 0 .. count - 1 have completed (the host saw their fences signalled).
  void frames_completed(uint64_t count);
  // The last recorded frame's pass times if it has completed and was timed; else empty (nothing waits).
  std::vector<PassTime> completed_timings();
  // What record() reported through the error callback since the last call (the frame was skipped: black).
  std::vector<std::string> take_errors();

 private:
  std::shared_ptr<std::vector<std::string>> errors_ = std::make_shared<std::vector<std::string>>();
  std::unique_ptr<scene::Renderer> renderer_;
};

}  // namespace morgana::demo
