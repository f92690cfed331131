#pragma once
// The yardstick of `morgana bench frame` (frame_over_reference): one full-screen pass at the frame's resolution
// sampling one RGBA16F texture into the target's format — what a frame's cheapest last pass costs on the same
// device, so that the ratio carries over between machines where absolute times do not.
#include <vulkan/vulkan.h>

#include "morgana/engine/context.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana::testkit {

class ReferencePass : NonCopyable {
 public:
  // The source texture (extent, RGBA16F) is made and filled here, once.
  ReferencePass(Context& ctx, VkExtent2D extent, VkFormat target_format);
  ~ReferencePass();

  // Draws into `target` (its contents discarded; left in COLOR_ATTACHMENT_OPTIMAL).
  void record(VkCommandBuffer cmd, const ImageRef& target) const;

 private:
  Context& ctx_;
  Pipeline pipeline_;
  Image source_;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace morgana::testkit
