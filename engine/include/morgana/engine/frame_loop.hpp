#pragma once
// The host's frame loop as morgana sees it: which frame is being recorded and which the GPU has finished. morgana
// submits nothing and waits for nothing, so everything that outlives a command buffer is tied to a frame index:
// staging memory is reused, and replaced resources are destroyed, once that frame has completed (Filament's
// deferred destruction, nvpro samples' frame rings). docs/design.md §4.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <span>

#include "morgana/engine/export.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana {

class Context;

// Frames 0 ... frames_completed - 1 have completed on the GPU (the host waited for their fences); `index` is the
// frame being recorded (index >= frames_completed). A host with N frames in flight passes its frame counter and
// the count of frames whose fences it has waited for.
struct FrameInfo {
  uint64_t index = 0;
  uint64_t frames_completed = 0;
};

// A slice of the staging ring: host-written memory that the GPU reads during the current frame (copy source,
// storage or uniform buffer, index buffer).
struct StagingSlice {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  void* mapped = nullptr;
};

class MORGANA_API FrameLoop : NonCopyable {
 public:
  explicit FrameLoop(Context& ctx);
  ~FrameLoop();  // runs every pending release: the host has waited for all frames (the teardown contract)

  // Starts (or continues) recording frame `info.index`; frees what completed frames held. Throws InputError when
  // the index goes backwards or frames_completed runs ahead of it.
  void begin(const FrameInfo& info);
  // The host waited for everything it recorded (offline helpers after a submit-and-wait): the next frame begins.
  void complete_all();
  const FrameInfo& frame() const { return frame_; }
  // Whether a resource last used in frame `f` is no longer read or written by the GPU.
  bool completed(uint64_t f) const { return f < frame_.frames_completed; }
  // The highest frame index recorded so far (the teardown check compares it with frames_completed).
  uint64_t last_recorded() const { return last_recorded_; }
  bool any_recorded() const { return any_recorded_; }
  void mark_recorded() {
    last_recorded_ = frame_.index;
    any_recorded_ = true;
  }

  // Runs `release` once the current frame has completed (a resource the current or an earlier frame may use).
  void release_later(std::function<void()> release);
  // Copies `bytes` into the ring; valid for the current frame. Aligned for any buffer use.
  StagingSlice stage(std::span<const uint8_t> bytes);
  // Stages `bytes` and records their copy to the start of `destination` (an upload pass's callback).
  void copy_to(VkCommandBuffer cmd, VkBuffer destination, std::span<const uint8_t> bytes);
  // Staging memory the ring has allocated (it grows only when a frame needs more than it holds).
  VkDeviceSize staging_capacity() const { return ring_.size; }
  size_t pending_releases() const { return releases_.size(); }

 private:
  void collect();
  struct Release {
    uint64_t frame;
    std::function<void()> release;
  };
  struct Block {
    uint64_t frame;
    VkDeviceSize begin, end;
  };
  Context& ctx_;
  FrameInfo frame_;
  uint64_t last_recorded_ = 0;
  bool any_recorded_ = false;
  std::deque<Release> releases_;
  Buffer ring_;
  VkDeviceSize head_ = 0;       // next free byte
  std::deque<Block> blocks_;    // live allocations, oldest first
  VkDeviceSize alignment_ = 256;
};

}  // namespace morgana
