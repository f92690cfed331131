#pragma once
// The Vulkan context morgana records with: either its own instance/device (demo, tools, tests) or a host
// engine's (library mode, docs/design.md §4). Single queue: lavapipe has one graphics|compute|transfer queue.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "morgana/engine/export.hpp"
#include "morgana/engine/non_copyable.hpp"

namespace morgana {

class FrameLoop;

// What a host engine hands morgana. The device must have Vulkan 1.3 with synchronization2 and
// dynamicRendering enabled, the core feature fragmentStoresAndAtomics (the tone mapper counts Inf/NaN pixels in
// its fragment shader; Context::create enables it where supported), and the VK_KHR_push_descriptor extension.
struct HostInit {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  // Every call morgana makes goes through it (volk-style loaders, layers); null: the Vulkan loader's.
  PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
  const VkAllocationCallbacks* allocator = nullptr;
  VkPipelineCache pipeline_cache = VK_NULL_HANDLE;  // the host's; null: morgana makes its own
  bool debug_labels = false;  // VK_EXT_debug_utils is enabled on the instance: label each pass
};

struct ContextOptions {
  // Khronos validation with synchronization validation; messages are counted (tests fail on any).
  bool validation = false;
  // MORGANA_DEVICE overrides this: "cpu" (lavapipe), "gpu" (discrete or integrated) or an index.
  std::string device;
  std::vector<std::string> instance_extensions;  // e.g. what glfwGetRequiredInstanceExtensions asks for
  bool swapchain = false;                        // enable VK_KHR_swapchain (the demo window)
  std::vector<uint8_t> pipeline_cache_data;      // a previous run's Context::pipeline_cache_data()
};

struct ValidationCounts {
  uint32_t errors = 0;
  uint32_t warnings = 0;
  uint32_t infos = 0;
  std::vector<std::string> messages;  // warnings and errors, first 64
};

// Where the debug messenger counts; shared so that messages sent while the context is destroyed (the object
// tracker's leak reports at vkDestroyDevice/vkDestroyInstance) can still be read afterwards.
class MORGANA_API ValidationLog {
 public:
  ValidationCounts counts() const;
  void reset();
  void add(bool error, bool warning, const char* message);

 private:
  mutable std::mutex mutex_;
  ValidationCounts counts_;
};

// Thread safety: record with a Context (and the Renderers on it, which share its frame loop) from one thread at a
// time, or guard it yourself. morgana never touches the queue: the host owns all submission and synchronises its
// queue itself (Vulkan's external-synchronisation rules); refraction tables build on morgana's own worker thread.
class MORGANA_API Context : NonCopyable {
 public:
  static std::unique_ptr<Context> create(const ContextOptions& options = {});
  static std::unique_ptr<Context> adopt(const HostInit& host);
  ~Context();

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkAllocationCallbacks* allocator() const { return allocator_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string device_name() const { return properties_.deviceName; }
  std::string driver_string() const { return driver_; }
  bool owns_device() const { return owns_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
  bool debug_labels() const { return debug_labels_; }
  VkPipelineCache pipeline_cache() const { return pipeline_cache_; }
  // The pipeline cache's contents, to pass back as ContextOptions::pipeline_cache_data next run.
  std::vector<uint8_t> pipeline_cache_data() const;

  ValidationCounts validation_counts() const { return log_->counts(); }
  void reset_validation_counts() { log_->reset(); }
  std::shared_ptr<const ValidationLog> validation_log() const { return log_; }

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const;

  // The host's frame loop (frame_loop.hpp): one per Context; renderers sharing a Context share the host's frames.
  FrameLoop& frames() { return *frames_; }


 private:
  Context() = default;
  void init_device_info();
  void init_frames();
  void init_pipeline_cache(const std::vector<uint8_t>& data);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  const VkAllocationCallbacks* allocator_ = nullptr;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::unique_ptr<FrameLoop> frames_;
  VkPipelineCache pipeline_cache_ = VK_NULL_HANDLE;
  bool owns_pipeline_cache_ = false;
  bool debug_labels_ = false;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::string driver_;
  bool owns_ = false;
  std::shared_ptr<ValidationLog> log_ = std::make_shared<ValidationLog>();
};

// Whether the Khronos validation layer is installed (`morgana info`).
MORGANA_API bool validation_layer_available();

}  // namespace morgana
