#pragma once
// A host engine of the tests' own, as an engine embeds morgana: its own instance (validation layer with
// synchronization validation, submit-time checks included), device, queue, command buffers and fences, and a
// vkGetInstanceProcAddr that counts the calls morgana makes through it (submits, waits, allocations).
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "morgana/engine/context.hpp"
#include "morgana/engine/non_copyable.hpp"

namespace morgana::test {

struct CallCounts {
  std::atomic<uint64_t> submits{0}, queue_waits{0}, fence_waits{0}, device_waits{0}, allocations{0};
  std::atomic<int64_t> live_bytes{0};
};
// What morgana called through the host's vkGetInstanceProcAddr.
CallCounts& call_counts();

struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkExtent2D extent{};
};

class CountingHost : NonCopyable {
 public:
  explicit CountingHost(uint32_t frames_in_flight);
  ~CountingHost();  // waits for the device, destroys everything it made

  // What Context::adopt takes, with the counting vkGetInstanceProcAddr.
  HostInit init() const;
  // The frame loop: waits for the slot's fence (the frame `frames_in_flight` ago), begins its command buffer.
  VkCommandBuffer begin_frame(uint64_t frame);
  void submit_frame(uint64_t frame);
  void wait_idle();
  // Colour targets (COLOR_ATTACHMENT | TRANSFER_SRC | TRANSFER_DST, RGBA8 UNORM) the host owns.
  HostImage create_target(VkExtent2D extent);
  void destroy_target(HostImage& image);

  std::vector<std::string> messages() const;  // validation warnings and errors so far
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }

 private:
  uint32_t frames_in_flight_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::vector<VkCommandBuffer> commands_;
  std::vector<VkFence> fences_;
  VkPhysicalDeviceMemoryProperties memory_{};
  struct Log {
    mutable std::mutex mutex;
    std::vector<std::string> messages;
  };
  std::unique_ptr<Log> log_ = std::make_unique<Log>();
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT*, void*);
};

}  // namespace morgana::test
