#include "frame_slots.hpp"

#include <algorithm>

#include "morgana/engine/context.hpp"
#include "morgana/engine/vk_check.hpp"

namespace morgana::demo {

FrameSlots::FrameSlots(Context& ctx, uint32_t count) : ctx_(ctx), slots_(count) {
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = ctx.queue_family();
  VK_CHECK(vkCreateCommandPool(ctx.device(), &pool, ctx.allocator(), &pool_));
  for (FrameSlot& slot : slots_) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &alloc, &slot.cmd));
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VK_CHECK(vkCreateFence(ctx.device(), &fence, ctx.allocator(), &slot.done));
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(vkCreateSemaphore(ctx.device(), &semaphore, ctx.allocator(), &slot.image_acquired));
  }
}

FrameSlots::~FrameSlots() {
  for (FrameSlot& slot : slots_) {
    vkDestroySemaphore(ctx_.device(), slot.image_acquired, ctx_.allocator());
    vkDestroyFence(ctx_.device(), slot.done, ctx_.allocator());
  }
  vkDestroyCommandPool(ctx_.device(), pool_, ctx_.allocator());  // frees the command buffers
}

void FrameSlots::submitted(FrameSlot& slot, uint64_t frame) {
  slot.frame = frame;
  slot.in_flight = true;
}

void FrameSlots::retire(FrameSlot& slot) {
  slot.in_flight = false;
  completed_ = std::max(completed_, slot.frame + 1);
}

void FrameSlots::wait(FrameSlot& slot) {
  if (!slot.in_flight) return;
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, &slot.done, VK_TRUE, UINT64_MAX));
  retire(slot);
}

bool FrameSlots::poll(FrameSlot& slot) {
  if (!slot.in_flight) return true;
  const VkResult status = vkGetFenceStatus(ctx_.device(), slot.done);
  if (status == VK_NOT_READY) return false;
  VK_CHECK(status);
  retire(slot);
  return true;
}

}  // namespace morgana::demo
