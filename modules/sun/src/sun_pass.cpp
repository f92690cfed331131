#include "morgana/sun/sun_pass.hpp"

#include <cmath>
#include <cstring>

#include "gpu_layout.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/frame_loop.hpp"
#include "morgana/engine/vk_check.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/sky/sky_texture.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/spirv/fullscreen_vert.h"
#include "morgana/spirv/sun_disc_frag.h"
#include "morgana/spirv/sun_disc_vert.h"
#include "morgana/spirv/sun_sky_frag.h"
#include "morgana/spirv/sun_sky_dome_frag.h"
#include "morgana/spirv/sun_sky_dome_vert.h"
#include "morgana/sun/sky_dome.hpp"
#include "morgana/sun/sun_directional_light.hpp"

namespace morgana::sun {
namespace {

constexpr VkFormat kHdr = VK_FORMAT_R16G16B16A16_SFLOAT;

bool same_table(const atmosphere::RefractionTable& a, const atmosphere::RefractionTable& b) {
  return a.bands_nm == b.bands_nm && a.sea_horizon == b.sea_horizon && a.bennett_scale == b.bennett_scale &&
         a.air_mass_scale == b.air_mass_scale && a.observer_pressure_hpa == b.observer_pressure_hpa &&
         a.observer_temperature_c == b.observer_temperature_c &&
         a.settings.observer_height_m == b.settings.observer_height_m && a.axis.end == b.axis.end &&
         a.axis.base_count == b.axis.base_count && a.texels == b.texels;
}

}  // namespace

SunPass::SunPass(Context& ctx) : ctx_(ctx) {
  colour_only_ = make_pipelines(VK_FORMAT_UNDEFINED);
  table_sampler_ = create_sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

SunPass::~SunPass() {
  destroy(ctx_, table_sampler_);
  for (Pipelines* set : {&colour_only_, &depth_tested_})
    for (Pipeline* p : {&set->sky, &set->dome, &set->disc}) destroy(ctx_, *p);
}

SunPass::Pipelines SunPass::make_pipelines(VkFormat depth_format) {
  Pipelines out;
  const VkDescriptorType sky_bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};
  GraphicsPipelineInfo sky;
  sky.vertex = spirv(morgana_spirv_fullscreen_vert);
  sky.fragment = spirv(morgana_spirv_sun_sky_frag);
  sky.bindings = sky_bindings;
  sky.push_constant_bytes = sizeof(SkyPush);
  sky.color_format = kHdr;
  sky.depth_format = depth_format;
  sky.depth_write = false;  // tested against the host's geometry, never written
  out.sky = create_graphics_pipeline(ctx_, sky);
  GraphicsPipelineInfo dome = sky;
  dome.vertex = spirv(morgana_spirv_sun_sky_dome_vert);
  dome.push_constant_bytes = sizeof(SkyDomePush);
  dome.fragment = spirv(morgana_spirv_sun_sky_dome_frag);
  out.dome = create_graphics_pipeline(ctx_, dome);
  const VkDescriptorType disc_bindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};
  GraphicsPipelineInfo disc = sky;
  disc.vertex = spirv(morgana_spirv_sun_disc_vert);
  disc.fragment = spirv(morgana_spirv_sun_disc_frag);
  disc.bindings = disc_bindings;
  disc.push_constant_bytes = sizeof(DiscPush);
  disc.alpha_blend = true;  // premultiplied over with alpha 0: additive, the sea mask stays
  out.disc = create_graphics_pipeline(ctx_, disc);
  return out;
}

const SunPass::Pipelines& SunPass::pipelines(bool depth_tested) {
  if (depth_tested && !depth_tested_.sky.pipeline) depth_tested_ = make_pipelines(VK_FORMAT_D32_SFLOAT);
  return depth_tested ? depth_tested_ : colour_only_;
}

void SunPass::set_table(std::shared_ptr<const atmosphere::RefractionTable> table) {
  if (!table) throw Error("SunPass::set_table: no table");
  if (table == table_) return;
  table_ = std::move(table);
  bands_turbidity_ = -1.0;  // the bands follow on the next add()
}

void SunPass::set_table(const atmosphere::RefractionTable& table) {
  if (table_ && same_table(*table_, table)) return;
  set_table(std::make_shared<const atmosphere::RefractionTable>(table));
}

void SunPass::update_bands(double turbidity) {
  if (!table_) throw Error("SunPass: set_table() before add()");
  if (turbidity == bands_turbidity_) return;
  bands_ = sun_bands(table_->bands_nm, turbidity);
  bands_turbidity_ = turbidity;
}

ApparentBox SunPass::apparent_extent(const SunFrame& frame) const {
  if (!table_) throw Error("SunPass: set_table() first");
  const std::vector<SunBand> bands = bands_turbidity_ == frame.turbidity ? bands_ : sun_bands(table_->bands_nm, frame.turbidity);
  const double pixel = std::max(double(frame.camera.position.w), 1e-6);
  return apparent_box(*table_, bands, frame.sun_elevation, frame.sun_azimuth, sky::kSolarRadius, 2.0 * pixel + 1e-4);
}

bool SunPass::visible(const SunFrame& frame) const { return !apparent_extent(frame).empty; }

PixelRect SunPass::sky_rect(const SunFrame& frame, std::uint32_t width, std::uint32_t height) const {
  if (!table_) throw Error("SunPass: set_table() first");
  if (!frame.sea_covers_below_horizon) return {0, 0, width, height};
  const double sea_horizon = table_->sea_horizon[table_->green_band()];
  return pixels_at_or_above(frame.camera, width, height, sea_horizon - 2.0 * double(frame.camera.position.w));
}

double SunPass::sky_sun_elevation(double true_elevation) const {
  if (!table_) throw Error("SunPass: set_table() first");
  return apparent_disc_centre_elevation(*table_, true_elevation);
}

graph::ImageHandle SunPass::add(graph::Graph& graph, graph::ImageHandle refraction_table,
                                graph::ImageHandle sky_texture, VkSampler sky_sampler, graph::ImageHandle hdr_target,
                                const SunFrame& frame, graph::ImageHandle host_depth) {
  require_range("sun_elevation (rad)", frame.sun_elevation, -M_PI / 2, M_PI / 2);
  require_range("turbidity", frame.turbidity, 1.0, 10.0);
  require_range("sun_azimuth (rad)", frame.sun_azimuth, -4.0 * M_PI, 4.0 * M_PI);
  require_range("pre_exposure", frame.pre_exposure, 1e-12, 1.0);
  for (const glm::vec4& axis : {frame.camera.centre_ray, frame.camera.right, frame.camera.up})
    if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z) || glm::length(glm::vec3(axis)) == 0.0f)
      throw InputError("camera: its forward, right and up axes must be finite and non-zero (Camera::gpu())");
  update_bands(frame.turbidity);
  const double sea_horizon = table_->sea_horizon[table_->green_band()];
  const glm::vec2 towards_sun(std::sin(frame.sun_azimuth), std::cos(frame.sun_azimuth));
  const SkyPush pixel_push{frame.camera, towards_sun, float(std::sin(sea_horizon)), float(frame.pre_exposure)};
  const DomeGrid dome = visible_dome_grid(frame.camera, frame.sun_azimuth, frame.sun_elevation, sea_horizon,
                                         int(sky::kSkyTextureWidth), int(sky::kSkyTextureHeight));
  // A wide view's dome has more triangles than a pixel sample costs (sun_pass.hpp).
  const bool per_pixel = frame.sky_shading == SkyShading::per_pixel ||
                         (frame.sky_shading == SkyShading::automatic && dome.cells() > kDomeMaxCells);
  const SkyDomePush dome_push{frame.camera,
                              towards_sun,
                              float(sea_horizon),
                              float(std::sin(sea_horizon)),
                              glm::ivec4(dome.column_count, dome.first_column, dome.fine_columns, dome.first_row),
                              glm::ivec4(dome.row_windows, 0),
                              float(dome.skirt),
                              float(frame.pre_exposure)};
  const uint32_t dome_vertices = uint32_t(6 * dome.cells());
  const ScreenRect disc = screen_rect(frame.camera, apparent_extent(frame));
  const DiscPush disc_push{
      frame.camera, {float(frame.sun_elevation), float(frame.sun_azimuth), float(sky::kSolarRadius)},
      float(frame.pre_exposure), glm::vec4(0.0f)};
  const SunTableStd430 block = disc.empty() ? SunTableStd430{} : table_block(*table_, bands_);
  const graph::ImageDesc target_desc = graph.image_desc(hdr_target);
  const PixelRect drawn = sky_rect(frame, target_desc.width, target_desc.height);
  const bool depth_tested = host_depth.valid();
  const Pipelines* drawn_with = &pipelines(depth_tested);
  graph.add_pass(
      disc.empty() ? "sun.sky" : "sun.sky+disc", graph::PassKind::Graphics,
      [&](graph::PassBuilder& b) {
        b.read(sky_texture, per_pixel ? graph::Use::FragmentSampled : graph::Use::VertexSampled);
        if (!disc.empty()) b.read(refraction_table, graph::Use::FragmentSampled);
        if (depth_tested) {
          b.read(hdr_target, graph::Use::ColorAttachment);  // the host's pixels stay
          b.read(host_depth, graph::Use::DepthAttachment);
        }
        hdr_target = b.write(hdr_target, graph::Use::ColorAttachment);
      },
      [this, per_pixel, pixel_push, dome_push, dome_vertices, sky_texture, sky_sampler, disc, disc_push, block,
       refraction_table, target = hdr_target, host_depth, drawn_with, drawn,
       reversed = frame.reversed_z](const graph::PassContext& pc) {
        VkCommandBuffer cmd = recording(pc).cmd;
        const ImageRef& img = image(pc, target);
        if (host_depth.valid()) {
          // Everything here lies at infinity: drawn at the far value (a viewport of zero depth range), it passes
          // only where the host's depth still holds the far value, so the host's geometry stays in front.
          begin_rendering(cmd, img, nullptr, &image(pc, host_depth), nullptr, true);
          const float far_value = reversed ? 0.0f : 1.0f;
          const VkViewport at_far{0, 0, float(img.extent.width), float(img.extent.height), far_value, far_value};
          vkCmdSetViewport(cmd, 0, 1, &at_far);
          vkCmdSetDepthCompareOp(cmd, reversed ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL);
        } else {
          begin_rendering(cmd, img, nullptr);  // every pixel is written
        }
        if (drawn.empty()) {  // the sea covers the view
          vkCmdEndRendering(cmd);
          return;
        }
        const VkRect2D scissor{{int32_t(drawn.x), int32_t(drawn.y)}, {drawn.width, drawn.height}};
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        const Descriptor sky = Descriptor::sampled_image(image(pc, sky_texture).view, sky_sampler);
        if (per_pixel) {
          bind(cmd, drawn_with->sky, {sky}, &pixel_push, sizeof(pixel_push));
          vkCmdDraw(cmd, 3, 1, 0, 0);
        } else {
          bind(cmd, drawn_with->dome, {sky}, &dome_push, sizeof(dome_push));
          vkCmdDraw(cmd, dome_vertices, 1, 0, 0);
        }
        if (!disc.empty()) {
          // The rectangle, widened by 2 pixels for the anti-aliased edge and snapped to pixel edges, is all the
          // disc's quad covers.
          const double w = img.extent.width, h = img.extent.height;
          DiscPush push = disc_push;
          push.rect = glm::vec4(std::max(0.0, std::floor(disc.u0 * w) - 2.0) / w,
                                std::max(0.0, std::floor(disc.v0 * h) - 2.0) / h,
                                std::min(w, std::ceil(disc.u1 * w) + 2.0) / w,
                                std::min(h, std::ceil(disc.v1 * h) + 2.0) / h);
          const StagingSlice staged = ctx_.frames().stage({reinterpret_cast<const uint8_t*>(&block), sizeof block});
          bind(cmd, drawn_with->disc,
               {Descriptor::storage_buffer(staged.buffer, staged.offset, sizeof block),
                Descriptor::sampled_image(image(pc, refraction_table).view, table_sampler_)},
               &push, sizeof(push));
          vkCmdDraw(cmd, 6, 1, 0, 0);
        }
        vkCmdEndRendering(cmd);
      });
  return hdr_target;
}

}  // namespace morgana::sun
