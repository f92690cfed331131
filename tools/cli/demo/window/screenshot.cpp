#include "screenshot.hpp"

#include <cstdio>
#include <filesystem>

#include "image_io.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"

namespace morgana::demo {

Screenshot::Screenshot(Context& ctx, const ImageRef& image, std::string path, Of of)
    : ctx_(ctx), image_(image), path_(std::move(path)), of_(of) {
  if (image.format != VK_FORMAT_B8G8R8A8_SRGB && image.format != VK_FORMAT_R8G8B8A8_SRGB &&
      image.format != VK_FORMAT_B8G8R8A8_UNORM && image.format != VK_FORMAT_R8G8B8A8_UNORM)
    throw Error("screenshot: the swapchain format is not 8-bit RGBA/BGRA");
  io::check_writable(path_);
  pixels_ = create_buffer(ctx, VkDeviceSize(image.extent.width) * image.extent.height * 4,
                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, Memory::host_visible);
}

Screenshot::~Screenshot() { destroy(ctx_, pixels_); }

void copy_to_host(VkCommandBuffer cmd, const ImageRef& image, const Buffer& pixels) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image.extent.width, image.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pixels.buffer, 1, &region);
  VkBufferMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  to_host.srcQueueFamilyIndex = to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.buffer = pixels.buffer;
  to_host.size = VK_WHOLE_SIZE;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void Screenshot::record(VkCommandBuffer cmd) {
  if (of_ == Of::window) {
    // After the panel's render pass, whose exit dependency makes its writes visible to transfer reads.
    image_barrier(cmd, image_.image, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    copy_to_host(cmd, image_, pixels_);
    // Reads need no availability operation: presentation waits on the frame's semaphore.
    image_barrier(cmd, image_.image, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_NONE,
                  VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    return;
  }
  copy_to_host(cmd, image_, pixels_);
  // The panel's pass draws over the image after the copy has read it (write after read: no access to make
  // available, only the order).
  image_barrier(cmd, image_.image, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
}

void Screenshot::save() const {
  io::Image8 png{image_.extent.width, image_.extent.height, {}};
  const auto* bytes = static_cast<const uint8_t*>(pixels_.mapped);
  png.rgba.assign(bytes, bytes + pixels_.size);
  const bool bgra = image_.format == VK_FORMAT_B8G8R8A8_SRGB || image_.format == VK_FORMAT_B8G8R8A8_UNORM;
  for (size_t i = 0; i < png.rgba.size(); i += 4) {
    if (bgra) std::swap(png.rgba[i], png.rgba[i + 2]);
    png.rgba[i + 3] = 255;  // the window is opaque whatever the renderer wrote to alpha
  }
  io::write_png(path_, png);
}

std::string next_screenshot_name(int& last, const char* extension) {
  while (true) {
    char name[40];
    std::snprintf(name, sizeof name, "morgana-demo-%03d.%s", ++last, extension);
    if (!std::filesystem::exists(name)) return name;
  }
}

}  // namespace morgana::demo
