#pragma once
// An EXR capture: the frame's linear radiance (morgana's second view of the frame, FrameTarget::hdr_output) in a
// float image of its own, copied to a host buffer and written through tools/image_io once the frame's fence has
// signalled.
#include <vulkan/vulkan.h>

#include <string>

#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana::demo {

class HdrCapture : NonCopyable {
 public:
  HdrCapture(Context& ctx, VkExtent2D extent, std::string path);
  ~HdrCapture();

  const ImageRef& image() const { return image_.ref; }  // the renderer's target
  void record(VkCommandBuffer cmd);  // after the renderer left image() in TRANSFER_SRC_OPTIMAL
  void save() const;                 // after the frame completed
  const std::string& path() const { return path_; }

 private:
  Context& ctx_;
  std::string path_;
  Image image_;
  Buffer pixels_;
};

}  // namespace morgana::demo
