#pragma once
// A copy of a swapchain image on its way to a PNG, written by save() once that frame's fence has signalled. The
// bytes are already display-encoded (SRGB format, or the renderer's curve).
// - Of::frame: the tone-mapped frame, before the panel is drawn over it. morgana leaves the image in
//   TRANSFER_SRC_OPTIMAL; record() copies it and hands the image on to the panel's render pass.
// - Of::window: what the window shows, panel included, after the panel's render pass (PRESENT_SRC_KHR, back to it).
#include <vulkan/vulkan.h>

#include <string>

#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana::demo {

class Screenshot : NonCopyable {
 public:
  enum class Of { frame, window };
  Screenshot(Context& ctx, const ImageRef& image, std::string path, Of of = Of::frame);
  ~Screenshot();

  void record(VkCommandBuffer cmd);
  void save() const;                 // after the frame completed
  const std::string& path() const { return path_; }

 private:
  Context& ctx_;
  ImageRef image_;
  std::string path_;
  Of of_;
  Buffer pixels_;
};

// The first of morgana-demo-001.png, -002.png, ... after number `last` that does not exist in the current folder;
// `last` becomes its number (so a screenshot still in flight is not overwritten by the next).
std::string next_screenshot_name(int& last, const char* extension = "png");

// Copies `image` (TRANSFER_SRC_OPTIMAL) into the host-visible `pixels`, made visible to the host after the fence.
void copy_to_host(VkCommandBuffer cmd, const ImageRef& image, const Buffer& pixels);

}  // namespace morgana::demo
