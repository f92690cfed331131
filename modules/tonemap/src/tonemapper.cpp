#include "morgana/tonemap/tonemapper.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "gpu_layout.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/spirv/fullscreen_vert.h"
#include "morgana/spirv/glare_down_comp.h"
#include "morgana/spirv/glare_up_comp.h"
#include "morgana/spirv/tonemap_display_frag.h"
#include "morgana/spirv/tonemap_expose_comp.h"
#include "morgana/spirv/tonemap_meter_comp.h"
#include "common/glsl_cpp.hpp"
#include "target_format.hpp"

namespace morgana::tonemap {

using namespace graph;

namespace {
constexpr VkDescriptorType kSampledAndStorage[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                   VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
constexpr VkDescriptorType kTwoStorage[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
constexpr VkDescriptorType kGlareDown[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
constexpr VkDescriptorType kGlareUp[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                         VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
constexpr VkFormat kGlareFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkDescriptorType kDisplayBindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                 VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                                 VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};

std::string extent_text(VkExtent2D e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }
}  // namespace

Tonemapper::Tonemapper(Context& ctx) : ctx_(ctx) {
  VkPhysicalDeviceFeatures features;
  vkGetPhysicalDeviceFeatures(ctx.physical_device(), &features);
  if (!features.fragmentStoresAndAtomics)
    throw Error("tonemap: the device lacks fragmentStoresAndAtomics, which the display pass needs to count Inf/NaN "
                "pixels");
  meter_ = create_compute_pipeline(ctx, spirv(morgana_spirv_tonemap_meter_comp), kSampledAndStorage,
                                   sizeof(gpu::MeterPush));
  expose_ = create_compute_pipeline(ctx, spirv(morgana_spirv_tonemap_expose_comp), kTwoStorage,
                                    sizeof(gpu::ExposePush));
  glare_down_ = create_compute_pipeline(ctx, spirv(morgana_spirv_glare_down_comp), kGlareDown, 0);
  glare_up_ = create_compute_pipeline(ctx, spirv(morgana_spirv_glare_up_comp), kGlareUp, sizeof(gpu::GlareUpPush));
  nearest_ = create_sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  linear_ = create_sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  // Host-visible so stats() reads it without a copy; 32 bytes, so no cost on a discrete GPU either.
  state_ = create_buffer(ctx, sizeof(gpu::ExposureState), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, Memory::host_visible);
  std::memset(state_.mapped, 0, sizeof(gpu::ExposureState));
}

Tonemapper::~Tonemapper() {
  for (DisplayPipeline& d : display_) destroy(ctx_, d.pipeline);
  destroy(ctx_, state_);
  destroy(ctx_, linear_);
  destroy(ctx_, nearest_);
  destroy(ctx_, expose_);
  destroy(ctx_, meter_);
  destroy(ctx_, glare_up_);
  destroy(ctx_, glare_down_);
}

const Pipeline& Tonemapper::display_pipeline(const DisplayVariant& v) {
  for (const DisplayPipeline& d : display_)
    if (d.variant == v) return d.pipeline;
  GraphicsPipelineInfo info;
  info.vertex = spirv(morgana_spirv_fullscreen_vert);
  info.fragment = spirv(morgana_spirv_tonemap_display_frag);
  // tonemap_display.frag's constant_ids: operator, upscale, shader encodes, dither, output, glare, white balance.
  const uint32_t constants[] = {uint32_t(v.op), v.upscale, !hardware_encodes_srgb(v.format), v.dither,
                                uint32_t(v.output), v.glare, v.white_balance};
  info.constants = constants;
  info.bindings = kDisplayBindings;
  info.push_constant_bytes = sizeof(gpu::DisplayPush);
  info.color_format = v.format;
  display_.push_back({v, create_graphics_pipeline(ctx_, info)});
  return display_.back().pipeline;
}

BufferHandle Tonemapper::import_state(Graph& graph, Executor& executor) {
  // The previous frame's last accesses: the expose pass wrote it, the display pass added to it. Host reads
  // (stats()) come after the frame's fence, so the final state only has to make the writes host-visible.
  const ImportState initial{kLayoutUndefined, kStageComputeShader | kStageVertexShader | kStageFragmentShader,
                            kAccessShaderStorageWrite};
  const ImportState final_state{kLayoutUndefined, kStageHost, kAccessHostRead};
  const BufferHandle state =
      graph.import_buffer("tonemap_state", {sizeof(gpu::ExposureState)}, initial, final_state);
  executor.bind(state, state_.buffer, state_.size);
  return state;
}

BufferHandle Tonemapper::add_luminance_pass(Graph& graph, ImageHandle hdr, BufferHandle state,
                                            const Settings& settings, double frame_seconds) {
  validate(settings);
  require_range("tonemap frame_seconds", frame_seconds, 0.0, 3600.0);
  BufferHandle partials =
      graph.create_buffer("tonemap_partials", {gpu::kMeterInvocations * sizeof(gpu::MeterPartial)});

  const gpu::MeterPush meter_push{float(settings.luminance_scale), float(settings.meter_max_luminance)};
  graph.add_pass(
      "tonemap_meter", PassKind::Compute,
      [&](PassBuilder& b) {
        b.read(hdr, Use::ComputeSampled);
        partials = b.write(partials, Use::ComputeStorage);
      },
      [this, hdr, partials, meter_push](const PassContext& pc) {
        VkCommandBuffer cmd = recording(pc).cmd;
        bind(cmd, meter_,
             {Descriptor::sampled_image(image(pc, hdr).view, nearest_),
              Descriptor::storage_buffer(buffer(pc, partials))},
             &meter_push, sizeof meter_push);
        vkCmdDispatch(cmd, 1, gpu::kMeterRows, 1);
      });

  const gpu::ExposePush expose_push{float(frame_seconds),
                                    float(settings.tau_up_s),
                                    float(settings.tau_down_s),
                                    float(settings.ev_compensation),
                                    float(settings.ev_min),
                                    float(settings.ev_max),
                                    float(settings.ev100),
                                    float(settings.luminance_scale),
                                    (settings.auto_exposure ? gpu::kExposeAuto : 0u) |
                                        (history_valid_ ? 0u : gpu::kExposeReset)};
  history_valid_ = true;
  luminance_scale_ = settings.luminance_scale;
  graph.add_pass(
      "tonemap_expose", PassKind::Compute,
      [&](PassBuilder& b) {
        b.read(partials, Use::ComputeStorage);
        b.read(state, Use::ComputeStorage);
        state = b.write(state, Use::ComputeStorage);
      },
      [this, partials, state, expose_push](const PassContext& pc) {
        VkCommandBuffer cmd = recording(pc).cmd;
        bind(cmd, expose_,
             {Descriptor::storage_buffer(buffer(pc, partials)), Descriptor::storage_buffer(buffer(pc, state))},
             &expose_push, sizeof expose_push);
        vkCmdDispatch(cmd, 1, 1, 1);
      });
  return state;
}

ImageHandle Tonemapper::add_glare_passes(Graph& graph, ImageHandle hdr, const GlareKernel& kernel) {
  // Down: the chain of 2x2 boxes; up: from the coarsest, each level's weight times it plus the coarser sum.
  std::vector<ImageHandle> chain{hdr};
  for (size_t k = 1; k <= kernel.level_weights.size(); ++k) {
    const ImageDesc finer = graph.image_desc(chain.back());
    const ImageDesc desc{std::max(1u, (finer.width + 1) / 2), std::max(1u, (finer.height + 1) / 2), uint32_t(kGlareFormat)};
    ImageHandle level = graph.create_image("glare level " + std::to_string(k), desc);
    graph.add_pass(
        "glare.down " + std::to_string(k), PassKind::Compute,
        [&](PassBuilder& b) {
          b.read(chain.back(), Use::ComputeSampled);
          level = b.write(level, Use::ComputeStorage);
        },
        [this, source = chain.back(), level, desc](const PassContext& pc) {
          bind(recording(pc).cmd, glare_down_,
               {Descriptor::sampled_image(image(pc, source).view, nearest_),
                Descriptor::storage_image(image(pc, level).view)});
          vkCmdDispatch(recording(pc).cmd, (desc.width + 7) / 8, (desc.height + 7) / 8, 1);
        });
    chain.push_back(level);
  }
  ImageHandle coarser_sum = chain.back();
  for (size_t k = kernel.level_weights.size(); k >= 1; --k) {
    const ImageDesc desc = graph.image_desc(chain[k]);
    ImageHandle sum = graph.create_image("glare sum " + std::to_string(k), {desc.width, desc.height, uint32_t(kGlareFormat)});
    const gpu::GlareUpPush push{float(kernel.level_weights[k - 1]), k == kernel.level_weights.size() ? 0.0f : 1.0f};
    graph.add_pass(
        "glare.up " + std::to_string(k), PassKind::Compute,
        [&](PassBuilder& b) {
          b.read(chain[k], Use::ComputeSampled);
          if (coarser_sum.index != chain[k].index) b.read(coarser_sum, Use::ComputeSampled);
          sum = b.write(sum, Use::ComputeStorage);
        },
        [this, level = chain[k], coarser_sum, sum, push, desc](const PassContext& pc) {
          bind(recording(pc).cmd, glare_up_,
               {Descriptor::sampled_image(image(pc, level).view, nearest_),
                Descriptor::sampled_image(image(pc, coarser_sum).view, nearest_),
                Descriptor::storage_image(image(pc, sum).view)},
               &push, sizeof push);
          vkCmdDispatch(recording(pc).cmd, (desc.width + 7) / 8, (desc.height + 7) / 8, 1);
        });
    coarser_sum = sum;
  }
  return coarser_sum;
}

ImageHandle Tonemapper::add_tonemap_pass(Graph& graph, ImageHandle hdr, ImageHandle target, BufferHandle state,
                                         const Settings& settings) {
  validate(settings);
  const ImageDesc hdr_desc = graph.image_desc(hdr);
  const GlareKernel kernel = settings.glare > 0.0
                                 ? glare_kernel(settings.pixel_angle_rad, hdr_desc.width, hdr_desc.height, settings.glare)
                                 : GlareKernel{};
  const bool glare = !kernel.level_weights.empty();
  const ImageHandle glare_sum = glare ? add_glare_passes(graph, hdr, kernel) : ImageHandle{};
  const gpu::DisplayPush push{float(settings.hable.shoulder_strength),
                              float(settings.hable.linear_strength),
                              float(settings.hable.linear_angle),
                              float(settings.hable.toe_strength),
                              float(settings.hable.toe_numerator),
                              float(settings.hable.toe_denominator),
                              float(settings.white_point),
                              0.0f,
                              settings.debug_nonfinite ? gpu::kDisplayDebugNonfinite : 0u,
                              0u,
                              0u,
                              float(settings.paper_white_nits),
                              {glm::vec4(glm::vec3(settings.white_balance[0]), 0.0f),
                               glm::vec4(glm::vec3(settings.white_balance[1]), 0.0f),
                               glm::vec4(glm::vec3(settings.white_balance[2]), 0.0f)},
                              float(kernel.kept)};
  const Operator op = settings.op;
  const Output output = settings.output;
  const bool white_balance = settings.white_balance != glm::dmat3(1.0);
  graph.add_pass(
      "tonemap", PassKind::Graphics,
      [&](PassBuilder& b) {
        b.read(hdr, Use::FragmentSampled);
        if (glare) b.read(glare_sum, Use::FragmentSampled);
        b.read(state, Use::GraphicsStorage);
        state = b.write(state, Use::GraphicsStorage);  // the non-finite count
        target = b.write(target, Use::ColorAttachment);
      },
      [this, hdr, target, state, push, op, output, glare, glare_sum, white_balance,
       dither = settings.dither](const PassContext& pc) {
        const ImageRef& source = image(pc, hdr);
        const ImageRef& destination = image(pc, target);
        require_output_format(output, destination.format);
        if (source.extent.width > destination.extent.width || source.extent.height > destination.extent.height)
          throw Error("tonemap: the HDR image is " + extent_text(source.extent) + ", larger than the target " +
                      extent_text(destination.extent) + "; it may be smaller (a render scale) or equal, not larger");
        const bool upscale =
            source.extent.width != destination.extent.width || source.extent.height != destination.extent.height;
        gpu::DisplayPush p = push;
        p.target_width = destination.extent.width;
        p.target_height = destination.extent.height;
        p.dither_levels = dither_levels(destination.format);
        // No dither where the format has no code values to dither between (float targets).
        const bool dithered = dither && p.dither_levels > 0.0f;
        VkCommandBuffer cmd = recording(pc).cmd;
        begin_rendering(cmd, destination, nullptr);
        bind(cmd, display_pipeline({destination.format, op, output, upscale, dithered, glare, white_balance}),
             {Descriptor::sampled_image(source.view, upscale ? linear_ : nearest_),
              Descriptor::storage_buffer(buffer(pc, state)),
              Descriptor::sampled_image(glare ? image(pc, glare_sum).view : source.view, nearest_)},
             &p, sizeof p);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });
  return target;
}

ImageHandle Tonemapper::add_passes(Graph& graph, Executor& executor, ImageHandle hdr, ImageHandle target,
                                   const Settings& settings, double frame_seconds) {
  BufferHandle state = import_state(graph, executor);
  state = add_luminance_pass(graph, hdr, state, settings, frame_seconds);
  return add_tonemap_pass(graph, hdr, target, state, settings);
}

Stats Tonemapper::stats() const {
  gpu::ExposureState s;
  std::memcpy(&s, state_.mapped, sizeof s);
  Stats out;
  out.nonfinite_pixels = s.nonfinite_pixels;
  out.finite_pixels = s.frame_pixels - s.nonfinite_pixels;
  out.log_average_luminance = std::exp2(double(s.log2_measured));
  out.adapted_luminance = std::exp2(double(s.log2_adapted));
  out.ev100 = s.ev100;
  out.exposure = s.exposure_scale / luminance_scale_;
  out.clamped_to_min = (s.clamp_flags & gpu::kClampedMin) != 0;
  out.clamped_to_max = (s.clamp_flags & gpu::kClampedMax) != 0;
  return out;
}

}  // namespace morgana::tonemap
