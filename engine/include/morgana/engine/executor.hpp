#pragma once
// The thin Vulkan executor of a compiled render-graph Plan (docs/design.md §3.6): it turns the plan's barriers into
// vkCmdPipelineBarrier2 calls, gives each slot a physical image/buffer and calls the passes' callbacks with
// resolved handles. Transients come from an ageing cache keyed by descriptor: one is reused only once the frame
// that last used it has completed (so each frame in flight has its own), and one unused for kTransientMaxAge
// frames is destroyed once that frame has completed (old sizes after a resize go away).
#include <vulkan/vulkan.h>

#include <vector>

#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana {

class Context;
class GpuTimer;

// What a pass callback records with: `const Recording& rec = recording(pc);`.
struct Recording {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  std::vector<ImageRef> slot_images;
  std::vector<VkBuffer> slot_buffers;
  std::vector<VkDeviceSize> slot_buffer_sizes;
  std::vector<VkBufferView> slot_buffer_views;  // transients with a texel_format
};

inline const Recording& recording(const graph::PassContext& pc) { return *pc.recording; }
inline const ImageRef& image(const graph::PassContext& pc, graph::ImageHandle h) {
  return recording(pc).slot_images[pc.slot(h)];
}
inline VkBuffer buffer(const graph::PassContext& pc, graph::BufferHandle h) {
  return recording(pc).slot_buffers[pc.slot(h)];
}
inline VkBufferView buffer_view(const graph::PassContext& pc, graph::BufferHandle h) {
  return recording(pc).slot_buffer_views[pc.slot(h)];
}

inline constexpr uint64_t kTransientMaxAge = 8;  // frames

class MORGANA_API Executor : NonCopyable {
 public:
  explicit Executor(Context& ctx);
  ~Executor();

  // The host's (or the caller's) physical resource behind an imported handle, for the next execute().
  void bind(graph::ImageHandle imported, const ImageRef& image);
  void bind(graph::BufferHandle imported, VkBuffer buffer, VkDeviceSize size);

  // Records the plan into `cmd`; with a timer, each executed pass is timed under its name.
  void execute(VkCommandBuffer cmd, const graph::Graph& graph, const graph::Plan& plan, GpuTimer* timer = nullptr);

  size_t transient_count() const { return images_.size() + buffers_.size(); }
  VkDeviceSize transient_bytes() const;

 private:
  struct CachedImage {
    graph::ImageDesc desc;
    uint32_t usage;
    Image image;
    uint64_t last_frame;
  };
  struct CachedBuffer {
    graph::BufferDesc desc;
    uint32_t usage;
    Buffer buffer;
    VkBufferView view;
    uint64_t last_frame;
  };
  void evict();
  void destroy_buffer(CachedBuffer& cached);
  Context& ctx_;
  std::vector<CachedImage> images_;
  std::vector<CachedBuffer> buffers_;
  std::vector<std::pair<uint32_t, ImageRef>> bound_images_;
  std::vector<std::pair<uint32_t, std::pair<VkBuffer, VkDeviceSize>>> bound_buffers_;
};

// Starts dynamic rendering into `color` (cleared to clear_rgba when given, else loaded) with an optional depth
// attachment (cleared to *clear_depth when given, else loaded; stored unless depth_read_only) and an optional
// second colour attachment for an AOV (cleared to 0), and sets the viewport and scissor to the full image.
MORGANA_API void begin_rendering(VkCommandBuffer cmd, const ImageRef& color, const float* clear_rgba,
                                 const ImageRef* depth = nullptr, const float* clear_depth = nullptr,
                                 bool depth_read_only = false, const ImageRef* cleared_aov = nullptr);

}  // namespace morgana
