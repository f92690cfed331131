#include "morgana/engine/pipeline.hpp"

#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_check.hpp"
#include "morgana/engine/vk_dispatch.hpp"

namespace morgana {

namespace {
VkShaderModule create_module(Context& ctx, std::span<const uint32_t> spirv) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(ctx.device(), &info, ctx.allocator(), &module));
  return module;
}

void create_layout(Context& ctx, Pipeline& p, std::span<const VkDescriptorType> bindings, uint32_t push_bytes) {
  p.push_descriptors = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(ctx.device(), "vkCmdPushDescriptorSetKHR"));
  if (!p.push_descriptors) throw Error("the device lacks VK_KHR_push_descriptor (enable it on the host device)");
  std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
  for (uint32_t i = 0; i < bindings.size(); ++i)
    layout_bindings.push_back({i, bindings[i], 1, p.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  set.bindingCount = uint32_t(layout_bindings.size());
  set.pBindings = layout_bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &set, ctx.allocator(), &p.set_layout));
  VkPushConstantRange range{p.stages, 0, push_bytes};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &p.set_layout;
  layout.pushConstantRangeCount = push_bytes ? 1 : 0;
  layout.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(ctx.device(), &layout, ctx.allocator(), &p.layout));
}
// constant_id i of a stage takes constants[i], 32 bits each; get() is null without constants.
class Specialization {
 public:
  explicit Specialization(std::span<const uint32_t> constants) {
    for (uint32_t i = 0; i < constants.size(); ++i)
      entries_.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
    info_ = {uint32_t(entries_.size()), entries_.data(), constants.size_bytes(), constants.data()};
  }
  Specialization(const Specialization&) = delete;
  Specialization& operator=(const Specialization&) = delete;
  const VkSpecializationInfo* get() const { return entries_.empty() ? nullptr : &info_; }

 private:
  std::vector<VkSpecializationMapEntry> entries_;
  VkSpecializationInfo info_{};
};
}  // namespace

Pipeline create_compute_pipeline(Context& ctx, std::span<const uint32_t> spirv,
                                 std::span<const VkDescriptorType> bindings, uint32_t push_constant_bytes,
                                 std::span<const uint32_t> constants) {
  Pipeline p;
  p.bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
  p.stages = VK_SHADER_STAGE_COMPUTE_BIT;
  create_layout(ctx, p, bindings, push_constant_bytes);
  VkShaderModule module = create_module(ctx, spirv);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  const Specialization specialization(constants);
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module,
                "main", specialization.get()};
  info.layout = p.layout;
  const VkResult result = vkCreateComputePipelines(ctx.device(), ctx.pipeline_cache(), 1, &info, ctx.allocator(), &p.pipeline);
  vkDestroyShaderModule(ctx.device(), module, ctx.allocator());
  VK_CHECK(result);
  return p;
}

Pipeline create_graphics_pipeline(Context& ctx, const GraphicsPipelineInfo& gi) {
  Pipeline p;
  p.bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;
  p.stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  create_layout(ctx, p, gi.bindings, gi.push_constant_bytes);
  VkShaderModule vs = create_module(ctx, gi.vertex);
  VkShaderModule fs = create_module(ctx, gi.fragment);
  const Specialization specialization(gi.constants);
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main",
       specialization.get()},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main",
       specialization.get()}};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = gi.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = gi.depth_format != VK_FORMAT_UNDEFINED;
  depth.depthWriteEnable = depth.depthTestEnable && gi.depth_write;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState attachment{};
  attachment.colorWriteMask = 0xF;
  if (gi.alpha_blend) {
    attachment.blendEnable = VK_TRUE;
    attachment.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
    attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    attachment.colorBlendOp = VK_BLEND_OP_ADD;
    attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  const bool aov = gi.aov_format != VK_FORMAT_UNDEFINED;
  VkPipelineColorBlendAttachmentState attachments[2] = {attachment, {}};
  attachments[1].colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = aov ? 2 : 1;
  blend.pAttachments = attachments;
  // The depth comparison follows the host's convention (reversed-Z or not) per draw.
  VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                     VK_DYNAMIC_STATE_DEPTH_COMPARE_OP};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = depth.depthTestEnable ? 3 : 2;
  dynamic.pDynamicStates = dynamic_states;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  const VkFormat color_formats[2] = {gi.color_format, gi.aov_format};
  rendering.colorAttachmentCount = aov ? 2 : 1;
  rendering.pColorAttachmentFormats = color_formats;
  rendering.depthAttachmentFormat = gi.depth_format;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = p.layout;
  const VkResult result = vkCreateGraphicsPipelines(ctx.device(), ctx.pipeline_cache(), 1, &info, ctx.allocator(), &p.pipeline);
  vkDestroyShaderModule(ctx.device(), vs, ctx.allocator());
  vkDestroyShaderModule(ctx.device(), fs, ctx.allocator());
  VK_CHECK(result);
  return p;
}

void destroy(Context& ctx, Pipeline& p) {
  if (p.pipeline) vkDestroyPipeline(ctx.device(), p.pipeline, ctx.allocator());
  if (p.layout) vkDestroyPipelineLayout(ctx.device(), p.layout, ctx.allocator());
  if (p.set_layout) vkDestroyDescriptorSetLayout(ctx.device(), p.set_layout, ctx.allocator());
  p = {};
}

Descriptor Descriptor::storage_buffer(VkBuffer b, VkDeviceSize offset, VkDeviceSize range) {
  return {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {b, offset, range}};
}
Descriptor Descriptor::uniform_buffer(VkBuffer b, VkDeviceSize offset, VkDeviceSize range) {
  return {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, {b, offset, range}};
}
Descriptor Descriptor::storage_image(VkImageView view) {
  return {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, {}, {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL}};
}
Descriptor Descriptor::sampled_image(VkImageView view, VkSampler sampler, VkImageLayout layout) {
  return {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, {}, {sampler, view, layout}};
}

void bind(VkCommandBuffer cmd, const Pipeline& p, std::span<const Descriptor> descriptors,
          const void* push_constants, uint32_t push_constant_bytes) {
  vkCmdBindPipeline(cmd, p.bind_point, p.pipeline);
  std::vector<VkWriteDescriptorSet> writes;
  writes.reserve(descriptors.size());
  uint32_t binding = 0;
  for (const Descriptor& d : descriptors) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding++;
    w.descriptorCount = 1;
    w.descriptorType = d.type;
    const bool is_buffer = d.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER || d.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    if (is_buffer)
      w.pBufferInfo = &d.buffer;
    else
      w.pImageInfo = &d.image;
    writes.push_back(w);
  }
  if (!writes.empty())
    p.push_descriptors(cmd, p.bind_point, p.layout, 0, uint32_t(writes.size()), writes.data());
  if (push_constant_bytes) vkCmdPushConstants(cmd, p.layout, p.stages, 0, push_constant_bytes, push_constants);
}

}  // namespace morgana
