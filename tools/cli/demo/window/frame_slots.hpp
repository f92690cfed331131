#pragma once
// The objects of each frame in flight: its command buffer, the fence that says it completed and the semaphore
// its swapchain image is acquired with (free again once that frame's fence has signalled); and the count of
// completed frames the host tells morgana, from the fences it has seen signalled. A fence's signal covers every
// batch submitted to the queue before it (Vulkan's submission order), so frame f's fence means frames 0 .. f done.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "morgana/engine/non_copyable.hpp"

namespace morgana {
class Context;
}

namespace morgana::demo {

struct FrameSlot {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;  // created signalled: the first wait on a slot returns at once
  VkSemaphore image_acquired = VK_NULL_HANDLE;
  uint64_t frame = 0;      // the frame last submitted with this slot
  bool in_flight = false;  // submitted, its fence not yet seen signalled
};

class FrameSlots : NonCopyable {
 public:
  FrameSlots(Context& ctx, uint32_t count);
  ~FrameSlots();  // after every submission completed (the demo's teardown waits for all fences first)

  uint32_t count() const { return uint32_t(slots_.size()); }
  FrameSlot& of_frame(uint64_t frame) { return slots_[frame % slots_.size()]; }
  void submitted(FrameSlot& slot, uint64_t frame);
  // Blocks until the slot's submission completed (at once when it is not in flight).
  void wait(FrameSlot& slot);
  // Whether it has completed, without blocking.
  bool poll(FrameSlot& slot);
  uint64_t frames_completed() const { return completed_; }

 private:
  void retire(FrameSlot& slot);
  Context& ctx_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::vector<FrameSlot> slots_;
  uint64_t completed_ = 0;
};

}  // namespace morgana::demo
