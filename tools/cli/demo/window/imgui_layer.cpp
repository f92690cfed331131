#include "imgui_layer.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <string>

#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_check.hpp"
#include "swapchain.hpp"

namespace morgana::demo {

namespace {
void check_backend(VkResult result) {
  if (result != VK_SUCCESS) throw Error("Dear ImGui's Vulkan backend: VkResult " + std::to_string(int(result)));
}

VkRenderPass create_render_pass(Context& ctx, VkFormat format) {
  VkAttachmentDescription color{};
  color.format = format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // morgana's frame is under the panel
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  // After morgana's barrier to COLOR_ATTACHMENT_OUTPUT (or the screenshot's), which this chains with. On exit, the
  // panel's writes are made visible to a window screenshot's copy; the present waits on a semaphore signalled
  // after all commands.
  VkSubpassDependency after_frame{};
  after_frame.srcSubpass = VK_SUBPASS_EXTERNAL;
  after_frame.dstSubpass = 0;
  after_frame.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after_frame.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after_frame.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  after_frame.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkSubpassDependency to_copy{};
  to_copy.srcSubpass = 0;
  to_copy.dstSubpass = VK_SUBPASS_EXTERNAL;
  to_copy.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  to_copy.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  to_copy.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  to_copy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  const VkSubpassDependency dependencies[] = {after_frame, to_copy};
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(ctx.device(), &info, ctx.allocator(), &pass));
  return pass;
}

// The font atlas upload: once, before the first frame (a wait here costs nothing).
void upload_fonts(Context& ctx) {
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = ctx.queue_family();
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(ctx.device(), &pool_info, ctx.allocator(), &pool));
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &alloc, &cmd));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(ctx.device(), &fence_info, ctx.allocator(), &fence));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  ImGui_ImplVulkan_CreateFontsTexture(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VK_CHECK(vkQueueSubmit(ctx.queue(), 1, &submit, fence));
  VK_CHECK(vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  vkDestroyFence(ctx.device(), fence, ctx.allocator());
  vkDestroyCommandPool(ctx.device(), pool, ctx.allocator());
}
}  // namespace

ImGuiLayer::ImGuiLayer(Context& ctx, GLFWwindow* window, uint32_t frames_in_flight)
    : ctx_(ctx), frames_in_flight_(frames_in_flight) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the current folder
  ImGui::StyleColorsDark();
  // Chains to the window's own key and resize callbacks, installed before.
  if (!ImGui_ImplGlfw_InitForVulkan(window, true)) throw Error("Dear ImGui: the GLFW backend did not start");
  VkDescriptorPoolSize font{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};  // the backend's one set: the font atlas
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  info.maxSets = 1;
  info.poolSizeCount = 1;
  info.pPoolSizes = &font;
  VK_CHECK(vkCreateDescriptorPool(ctx.device(), &info, ctx.allocator(), &pool_));
}

ImGuiLayer::~ImGuiLayer() {
  destroy_framebuffers();
  if (backend_) ImGui_ImplVulkan_Shutdown();
  if (render_pass_) vkDestroyRenderPass(ctx_.device(), render_pass_, ctx_.allocator());
  vkDestroyDescriptorPool(ctx_.device(), pool_, ctx_.allocator());
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::init_backend(VkFormat format) {
  if (backend_) ImGui_ImplVulkan_Shutdown();
  if (render_pass_) vkDestroyRenderPass(ctx_.device(), render_pass_, ctx_.allocator());
  backend_ = false;
  render_pass_ = create_render_pass(ctx_, format);
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx_.instance();
  info.PhysicalDevice = ctx_.physical_device();
  info.Device = ctx_.device();
  info.QueueFamily = ctx_.queue_family();
  info.Queue = ctx_.queue();
  info.PipelineCache = ctx_.pipeline_cache();
  info.DescriptorPool = pool_;
  info.MinImageCount = std::max(2u, frames_in_flight_);
  info.ImageCount = info.MinImageCount;  // buffer pairs: one per frame in flight (not per swapchain image)
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.Allocator = ctx_.allocator();
  info.CheckVkResultFn = check_backend;
  if (!ImGui_ImplVulkan_Init(&info, render_pass_)) throw Error("Dear ImGui: the Vulkan backend did not start");
  backend_ = true;
  upload_fonts(ctx_);
  format_ = format;
}

void ImGuiLayer::destroy_framebuffers() {
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(ctx_.device(), fb, ctx_.allocator());
  framebuffers_.clear();
}

void ImGuiLayer::set_swapchain(const Swapchain& swapchain) {
  destroy_framebuffers();
  if (swapchain.format != format_) init_backend(swapchain.format);
  extent_ = swapchain.extent;
  for (const ImageRef& image : swapchain.images) {
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = render_pass_;
    info.attachmentCount = 1;
    info.pAttachments = &image.view;
    info.width = extent_.width;
    info.height = extent_.height;
    info.layers = 1;
    VK_CHECK(vkCreateFramebuffer(ctx_.device(), &info, ctx_.allocator(), &framebuffers_.emplace_back()));
  }
}

void ImGuiLayer::begin_frame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::record(VkCommandBuffer cmd, uint32_t image_index) {
  ImGui::Render();
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass_;
  begin.framebuffer = framebuffers_.at(image_index);
  begin.renderArea.extent = extent_;
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  vkCmdEndRenderPass(cmd);
}

bool ImGuiLayer::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace morgana::demo
