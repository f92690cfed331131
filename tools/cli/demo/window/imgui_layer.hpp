#pragma once
// Dear ImGui in the demo's frame: the GLFW backend for input, and the 1.86 Vulkan backend drawing in one render
// pass over the swapchain image after morgana's frame (loadOp LOAD; the image arrives in COLOR_ATTACHMENT_OPTIMAL
// and leaves in PRESENT_SRC_KHR). The backend keeps one vertex/index buffer pair per frame in flight and cycles
// through them once per recorded frame, so a pair is rewritten only after the fence of the frame that read it.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "morgana/engine/non_copyable.hpp"

struct GLFWwindow;

namespace morgana {
class Context;
}

namespace morgana::demo {

struct Swapchain;

class ImGuiLayer : NonCopyable {
 public:
  ImGuiLayer(Context& ctx, GLFWwindow* window, uint32_t frames_in_flight);
  ~ImGuiLayer();  // after every frame that drew the panel has completed

  // Framebuffers for the swapchain's images (and the render pass and pipeline again when its format changed).
  // The caller has waited for every frame that used the old ones.
  void set_swapchain(const Swapchain& swapchain);

  void begin_frame();  // ImGui::NewFrame(): widgets may be drawn until record()
  // ImGui::Render() and the render pass over swapchain image `image_index`.
  void record(VkCommandBuffer cmd, uint32_t image_index);
  // The panel is typing or has focus: the demo's own keys are not for it.
  bool wants_keyboard() const;

 private:
  void init_backend(VkFormat format);
  void destroy_framebuffers();

  Context& ctx_;
  uint32_t frames_in_flight_;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  bool backend_ = false;
  VkExtent2D extent_{};
  std::vector<VkFramebuffer> framebuffers_;  // one per swapchain image
};

}  // namespace morgana::demo
