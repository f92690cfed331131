#pragma once
// Every Vulkan call morgana makes goes through these pointers, loaded from the vkGetInstanceProcAddr the host
// hands over (HostInit) or the loader's (Context::create): hosts built on volk, layers that wrap calls and tests
// that count them all see morgana's calls. The library is compiled with VK_NO_PROTOTYPES, so a direct call to the
// loader cannot slip in. The table is process-wide (one vkGetInstanceProcAddr per process): each Context loads
// it again from its own, and loader trampolines dispatch on the handle, so several devices can share it.
#include <vulkan/vulkan.h>

#include "morgana/engine/export.hpp"

// Functions callable without an instance.
#define MORGANA_VK_GLOBAL_FUNCTIONS(X) \
  X(vkCreateInstance)                  \
  X(vkEnumerateInstanceLayerProperties)

// Everything else, loaded through vkGetInstanceProcAddr(instance, name). Extension functions are null when the
// extension is not enabled.
#define MORGANA_VK_INSTANCE_FUNCTIONS(X)       \
  X(vkDestroyInstance)                         \
  X(vkEnumeratePhysicalDevices)                \
  X(vkEnumerateDeviceExtensionProperties)      \
  X(vkGetPhysicalDeviceFeatures)               \
  X(vkGetPhysicalDeviceFeatures2)              \
  X(vkGetPhysicalDeviceFormatProperties)       \
  X(vkGetPhysicalDeviceMemoryProperties)       \
  X(vkGetPhysicalDeviceProperties)             \
  X(vkGetPhysicalDeviceProperties2)            \
  X(vkGetPhysicalDeviceQueueFamilyProperties)  \
  X(vkCreateDebugUtilsMessengerEXT)            \
  X(vkDestroyDebugUtilsMessengerEXT)           \
  X(vkCmdBeginDebugUtilsLabelEXT)              \
  X(vkCmdEndDebugUtilsLabelEXT)                \
  X(vkCreateDevice)                            \
  X(vkDestroyDevice)                           \
  X(vkGetDeviceQueue)                          \
  X(vkGetDeviceProcAddr)                       \
  X(vkDeviceWaitIdle)                          \
  X(vkQueueSubmit2)                            \
  X(vkQueueWaitIdle)                           \
  X(vkAllocateCommandBuffers)                  \
  X(vkFreeCommandBuffers)                      \
  X(vkBeginCommandBuffer)                      \
  X(vkEndCommandBuffer)                        \
  X(vkCreateCommandPool)                       \
  X(vkDestroyCommandPool)                      \
  X(vkCreateFence)                             \
  X(vkDestroyFence)                            \
  X(vkWaitForFences)                           \
  X(vkResetFences)                             \
  X(vkAllocateMemory)                          \
  X(vkFreeMemory)                              \
  X(vkMapMemory)                               \
  X(vkCreateBuffer)                            \
  X(vkDestroyBuffer)                           \
  X(vkCreateBufferView)                        \
  X(vkDestroyBufferView)                       \
  X(vkGetBufferMemoryRequirements)             \
  X(vkBindBufferMemory)                        \
  X(vkCreateImage)                             \
  X(vkDestroyImage)                            \
  X(vkCreateImageView)                         \
  X(vkDestroyImageView)                        \
  X(vkGetImageMemoryRequirements)              \
  X(vkBindImageMemory)                         \
  X(vkCreateSampler)                           \
  X(vkDestroySampler)                          \
  X(vkCreateShaderModule)                      \
  X(vkDestroyShaderModule)                     \
  X(vkCreateDescriptorSetLayout)               \
  X(vkDestroyDescriptorSetLayout)              \
  X(vkCreatePipelineLayout)                    \
  X(vkDestroyPipelineLayout)                   \
  X(vkCreatePipelineCache)                     \
  X(vkDestroyPipelineCache)                    \
  X(vkGetPipelineCacheData)                    \
  X(vkCreateComputePipelines)                  \
  X(vkCreateGraphicsPipelines)                 \
  X(vkDestroyPipeline)                         \
  X(vkCreateQueryPool)                         \
  X(vkDestroyQueryPool)                        \
  X(vkGetQueryPoolResults)                     \
  X(vkCmdResetQueryPool)                       \
  X(vkCmdWriteTimestamp2)                      \
  X(vkCmdPipelineBarrier2)                     \
  X(vkCmdBeginRendering)                       \
  X(vkCmdEndRendering)                         \
  X(vkCmdSetViewport)                          \
  X(vkCmdSetScissor)                           \
  X(vkCmdSetDepthCompareOp)                    \
  X(vkCmdClearDepthStencilImage)               \
  X(vkCmdBindPipeline)                         \
  X(vkCmdBindIndexBuffer)                      \
  X(vkCmdPushConstants)                        \
  X(vkCmdPushDescriptorSetKHR)                 \
  X(vkCmdDraw)                                 \
  X(vkCmdDrawIndexed)                          \
  X(vkCmdDispatch)                             \
  X(vkCmdCopyBuffer)                           \
  X(vkCmdCopyBufferToImage)                    \
  X(vkCmdCopyImageToBuffer)                    \
  X(vkCmdBlitImage)                            \
  X(vkCmdClearColorImage)                      \
  X(vkCmdUpdateBuffer)

namespace morgana {

#define MORGANA_VK_DECLARE(name) extern MORGANA_API PFN_##name name;
MORGANA_VK_GLOBAL_FUNCTIONS(MORGANA_VK_DECLARE)
MORGANA_VK_INSTANCE_FUNCTIONS(MORGANA_VK_DECLARE)
#undef MORGANA_VK_DECLARE

// Loads the table: the global functions always, the others when `instance` is set. Throws Error naming a core
// function the host's vkGetInstanceProcAddr does not return.
MORGANA_API void load_vulkan(PFN_vkGetInstanceProcAddr get_instance_proc_addr, VkInstance instance);
// The Vulkan loader's own vkGetInstanceProcAddr (what Context::create uses).
MORGANA_API PFN_vkGetInstanceProcAddr loader_get_instance_proc_addr();

}  // namespace morgana
