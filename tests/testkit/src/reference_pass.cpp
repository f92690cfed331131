#include "morgana/testkit/reference_pass.hpp"

#include <vector>

#include "morgana/engine/executor.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/spirv/fullscreen_vert.h"
#include "morgana/spirv/reference_pass_frag.h"
#include "morgana/testkit/offline.hpp"

namespace morgana::testkit {

ReferencePass::ReferencePass(Context& ctx, VkExtent2D extent, VkFormat target_format) : ctx_(ctx) {
  static constexpr VkDescriptorType kBindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};
  GraphicsPipelineInfo info;
  info.vertex = spirv(morgana_spirv_fullscreen_vert);
  info.fragment = spirv(morgana_spirv_reference_pass_frag);
  info.bindings = kBindings;
  info.color_format = target_format;
  pipeline_ = create_graphics_pipeline(ctx, info);
  source_ = create_image(ctx, {extent, VK_FORMAT_R16G16B16A16_SFLOAT,
                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
  // Half-float 0x3c00 = 1.0 in every channel: a defined texture (its contents do not change the cost).
  const std::vector<uint16_t> ones(size_t(extent.width) * extent.height * 4, 0x3c00);
  upload(ctx, source_.ref, {reinterpret_cast<const uint8_t*>(ones.data()), ones.size() * 2},
         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  sampler_ = create_sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

ReferencePass::~ReferencePass() {
  destroy(ctx_, sampler_);
  destroy(ctx_, source_);
  destroy(ctx_, pipeline_);
}

void ReferencePass::record(VkCommandBuffer cmd, const ImageRef& target) const {
  image_barrier(cmd, target.image, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  begin_rendering(cmd, target, nullptr);
  bind(cmd, pipeline_, {Descriptor::sampled_image(source_.ref.view, sampler_)});
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace morgana::testkit
