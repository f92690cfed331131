#include "morgana/ocean/ocean_surface_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/frame_loop.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/spirv/ocean_grid_lighting_comp.h"
#include "morgana/spirv/ocean_surface_frag.h"
#include "morgana/spirv/ocean_surface_gouraud_frag.h"
#include "morgana/spirv/ocean_surface_gouraud_vert.h"
#include "morgana/spirv/ocean_surface_vert.h"
#include "surface_grid.hpp"
#include "surface_uniforms.hpp"

namespace morgana::ocean {

namespace {
// ocean_surface_layout.glsl's: the block, the field, the sky texture, the refraction table.
constexpr VkDescriptorType kBindings[] = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                          VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                          VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};
// ocean_grid_lighting.comp's: those, then the lit grid it writes.
constexpr VkDescriptorType kLightingBindings[] = {
    VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
    VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
// ocean_surface_gouraud.vert's: the lit grid.
constexpr VkDescriptorType kGouraudBindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
constexpr std::uint32_t kLitVertexBytes = 32;  // OceanLitVertex (ocean_lit_vertex.glsl): two vec4
constexpr std::uint32_t kLightingGroupSize = 64;  // ocean_grid_lighting.comp's local_size_x

// What ocean_surface_layout.glsl reads.
struct SurfaceInputs {
  graph::ImageHandle field, sky_texture, refraction_table;
  VkSampler field_sampler, sky_sampler, table_sampler;
};

// Binds `pipeline` with `block` (staged in the frame's ring) and the inputs as bindings 0-3, and `lit`, when given,
// as binding 4 (the lighting pass's output).
void bind_surface(VkCommandBuffer cmd, FrameLoop& frames, const Pipeline& pipeline, const graph::PassContext& pc,
                  const detail::SurfaceUniforms& block, const SurfaceInputs& in, VkBuffer lit = VK_NULL_HANDLE) {
  const StagingSlice uniforms = frames.stage({reinterpret_cast<const std::uint8_t*>(&block), sizeof block});
  const Descriptor descriptors[] = {Descriptor::uniform_buffer(uniforms.buffer, uniforms.offset, sizeof block),
                                    Descriptor::sampled_image(image(pc, in.field).view, in.field_sampler),
                                    Descriptor::sampled_image(image(pc, in.sky_texture).view, in.sky_sampler),
                                    Descriptor::sampled_image(image(pc, in.refraction_table).view, in.table_sampler),
                                    Descriptor::storage_buffer(lit)};
  morgana::bind(cmd, pipeline, std::span<const Descriptor>(descriptors, lit != VK_NULL_HANDLE ? 5 : 4));
}
}  // namespace

OceanSurfacePass::OceanSurfacePass(Context& ctx) : ctx_(ctx) {
  field_sampler_ = create_sampler(ctx, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  table_sampler_ = create_sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

void OceanSurfacePass::prepare(bool per_pixel_shading, std::uint32_t sky_taps) {
  pipeline(per_pixel_shading, false, sky_taps);
  pipeline(true, false, sky_taps);  // the underlay's
  if (!per_pixel_shading) lighting_pipeline(sky_taps);
}

// Each shading's pipeline is made when first asked for: a sea shaded per pixel never compiles the per-vertex one,
// a frame without the foam AOV never the ones with its attachment. The shading stage takes the sky taps as its
// specialization constant 0 (a loop bound lavapipe unrolls; a uniform one would be re-optimised at every draw);
// per-vertex shading is done by the lighting pass, so its draw has none.
const Pipeline& OceanSurfacePass::pipeline(bool per_pixel_shading, bool foam_aov, std::uint32_t sky_taps) {
  if (!per_pixel_shading) sky_taps = 0;
  Pipeline& pipeline = pipelines_[{per_pixel_shading, foam_aov, sky_taps}];
  if (pipeline.pipeline != VK_NULL_HANDLE) return pipeline;
  GraphicsPipelineInfo info;
  info.vertex =
      per_pixel_shading ? spirv(morgana_spirv_ocean_surface_vert) : spirv(morgana_spirv_ocean_surface_gouraud_vert);
  info.fragment =
      per_pixel_shading ? spirv(morgana_spirv_ocean_surface_frag) : spirv(morgana_spirv_ocean_surface_gouraud_frag);
  info.bindings = per_pixel_shading ? std::span<const VkDescriptorType>(kBindings)
                                    : std::span<const VkDescriptorType>(kGouraudBindings);
  info.color_format = kSurfaceColorFormat;
  info.depth_format = kSurfaceDepthFormat;
  if (foam_aov) info.aov_format = kFoamFormat;
  const std::uint32_t constants[] = {sky_taps};
  if (per_pixel_shading) info.constants = constants;
  pipeline = create_graphics_pipeline(ctx_, info);
  return pipeline;
}

const Pipeline& OceanSurfacePass::lighting_pipeline(std::uint32_t sky_taps) {
  Pipeline& pipeline = lighting_pipelines_[sky_taps];
  if (pipeline.pipeline != VK_NULL_HANDLE) return pipeline;
  const std::uint32_t constants[] = {sky_taps};
  pipeline = create_compute_pipeline(ctx_, spirv(morgana_spirv_ocean_grid_lighting_comp), kLightingBindings, 0,
                                     constants);
  return pipeline;
}

OceanSurfacePass::~OceanSurfacePass() {
  destroy(ctx_, indices_);
  destroy(ctx_, table_sampler_);
  destroy(ctx_, field_sampler_);
  for (auto& [key, p] : pipelines_) destroy(ctx_, p);
  for (auto& [key, p] : lighting_pipelines_) destroy(ctx_, p);
}

void OceanSurfacePass::ensure_indices(std::uint32_t columns, std::uint32_t rows) {
  if (columns == index_columns_ && rows <= index_rows_) return;
  std::vector<std::uint32_t>& indices = pending_indices_;
  indices.clear();
  indices.reserve(std::size_t(columns - 1) * (rows - 1) * 6);
  for (std::uint32_t r = 0; r + 1 < rows; ++r)
    for (std::uint32_t c = 0; c + 1 < columns; ++c) {
      const std::uint32_t a = r * columns + c, b = a + 1, d = a + columns, e = d + 1;
      indices.insert(indices.end(), {a, d, b, b, d, e});
    }
  if (indices_.buffer) ctx_.frames().release_later([ctx = &ctx_, old = indices_]() mutable { destroy(*ctx, old); });
  indices_ = create_buffer(ctx_, indices.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                           Memory::device_local);
  index_columns_ = columns;
  index_rows_ = rows;
}

graph::BufferHandle OceanSurfacePass::import_indices(graph::Graph& g, Executor& executor) {
  using namespace graph;
  const ImportState drawn{kLayoutUndefined, kStageVertexInput, kAccessIndexRead};
  const ImportState left_for_later{kLayoutUndefined, kStageVertexInput, kAccessIndexRead, false};
  const bool upload = !pending_indices_.empty();
  BufferHandle handle =
      g.import_buffer("ocean grid indices", {indices_.size}, upload ? ImportState{} : drawn, left_for_later);
  executor.bind(handle, indices_.buffer, indices_.size);
  if (!upload) return handle;
  BufferHandle written;
  g.add_pass(
      "ocean grid indices upload", PassKind::Transfer,
      [&](PassBuilder& b) { written = b.write(handle, Use::TransferDst); },
      [this, handle, indices = std::make_shared<const std::vector<std::uint32_t>>(pending_indices_)](
          const PassContext& pc) {
        ctx_.frames().copy_to(recording(pc).cmd, buffer(pc, handle),
                              {reinterpret_cast<const std::uint8_t*>(indices->data()),
                               indices->size() * sizeof(std::uint32_t)});
        pending_indices_.clear();  // uploaded by the frame that records the copy
      });
  return written;
}

SurfaceOutputs OceanSurfacePass::add(graph::Graph& g, Executor& executor, const OceanWavesOutputs& waves,
                                     graph::ImageHandle refraction_table, graph::ImageHandle sky_texture,
                                     VkSampler sky_sampler, const atmosphere::RefractionTable& table,
                                     graph::ImageHandle hdr_target, graph::ImageHandle depth,
                                     const SurfaceFrame& frame, graph::ImageHandle foam) {
  using namespace graph;
  const detail::SurfaceSetup setup = detail::surface_setup(waves, table, frame);
  const detail::SurfaceUniforms u = setup.uniforms;
  if (setup.grid.rows > 0) ensure_indices(setup.grid.columns, setup.max_rows);
  const std::uint32_t index_count = setup.grid.rows > 1 ? (setup.grid.columns - 1) * (setup.grid.rows - 1) * 6 : 0;

  const BufferHandle indices = index_count > 0 ? import_indices(g, executor) : BufferHandle{};
  SurfaceOutputs out;
  out.triangles = index_count / 3;
  out.sea_horizon = setup.uniforms.sea_horizon;
  const graph::ImageHandle field = waves.field;
  const SurfaceInputs inputs{field, sky_texture, refraction_table, field_sampler_, sky_sampler, table_sampler_};
  // Per-vertex shading: each vertex placed and shaded once, by the lighting pass, into the lit grid.
  BufferHandle lit;
  if (!frame.per_pixel_shading && index_count > 0) {
    // Sized, like the index buffer, for the most rows this target's grid can have: a moving camera changes the
    // rows drawn, not the buffer the frames reuse.
    const std::uint32_t vertices = setup.grid.columns * setup.grid.rows;
    const std::uint64_t lit_bytes = std::uint64_t(setup.grid.columns) * setup.max_rows * kLitVertexBytes;
    const BufferHandle lit_grid = g.create_buffer("ocean lit grid", {lit_bytes});
    g.add_pass(
        "ocean grid lighting", PassKind::Compute,
        [&](PassBuilder& b) {
          b.read(refraction_table, Use::ComputeSampled);
          b.read(field, Use::ComputeSampled);
          b.read(sky_texture, Use::ComputeSampled);
          lit = b.write(lit_grid, Use::ComputeStorage);
        },
        [this, u, inputs, lit_grid, vertices, lighting = &lighting_pipeline(frame.sky_taps)](const PassContext& pc) {
          const VkCommandBuffer cmd = recording(pc).cmd;
          bind_surface(cmd, ctx_.frames(), *lighting, pc, u, inputs, buffer(pc, lit_grid));
          vkCmdDispatch(cmd, groups(vertices, kLightingGroupSize), 1, 1);
        });
  }
  g.add_pass(
      "ocean surface", PassKind::Graphics,
      [&](PassBuilder& b) {
        if (indices.valid()) b.read(indices, Use::IndexBuffer);
        if (lit.valid()) b.read(lit, Use::GraphicsStorage);
        b.read(refraction_table, Use::VertexSampled);
        b.read(refraction_table, Use::FragmentSampled);
        b.read(field, Use::VertexSampled);
        b.read(field, Use::FragmentSampled);
        b.read(sky_texture, Use::VertexSampled);
        b.read(sky_texture, Use::FragmentSampled);
        b.read(hdr_target, Use::ColorAttachment);
        out.hdr = b.write(hdr_target, Use::ColorAttachment);
        if (frame.depth_holds_host_geometry) b.read(depth, Use::DepthAttachment);
        out.depth = b.write(depth, Use::DepthAttachment);
        if (foam.valid()) out.foam = b.write(foam, Use::ColorAttachment);
      },
      [this, u, underlay = setup.underlay, underlay_vertices = setup.underlay_vertices, indices, lit, inputs,
       hdr_target, depth, foam, index_count,
       pipeline = &pipeline(frame.per_pixel_shading, foam.valid(), frame.sky_taps),
       underlay_pipeline = &pipeline(true, foam.valid(), frame.sky_taps),
       reversed = frame.reversed_z, load = frame.depth_holds_host_geometry](const PassContext& pc) {
        const VkCommandBuffer cmd = recording(pc).cmd;
        const ImageRef& depth_image = image(pc, depth);
        const float far_value = reversed ? 0.0f : 1.0f;
        begin_rendering(cmd, image(pc, hdr_target), nullptr, &depth_image, load ? nullptr : &far_value, false,
                        foam.valid() ? &image(pc, foam) : nullptr);
        if (index_count > 0) {
          // The sea, then the underlay (a coarser grid, undisplaced, at the depth just in front of the far value):
          // wherever the displaced grid leaves the screen (narrow views of high waves, crests through the near
          // plane, steep views from low eyes) the undisplaced sea shows through, so no pixel below the sea horizon
          // is left to the sky. Drawn second and shaded per pixel whatever the sea's shading, its covered
          // fragments fail the early depth test unshaded: it costs its few vertices and the holes' pixels.
          // Host-written ring memory is read directly as each draw's uniform block.
          vkCmdSetDepthCompareOp(cmd, reversed ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS);
          if (lit.valid())
            morgana::bind(cmd, *pipeline, {Descriptor::storage_buffer(buffer(pc, lit))});
          else
            bind_surface(cmd, ctx_.frames(), *pipeline, pc, u, inputs);
          vkCmdBindIndexBuffer(cmd, buffer(pc, indices), 0, VK_INDEX_TYPE_UINT32);
          vkCmdDrawIndexed(cmd, index_count, 1, 0, 0, 0);
          bind_surface(cmd, ctx_.frames(), *underlay_pipeline, pc, underlay, inputs);
          vkCmdDraw(cmd, underlay_vertices, 1, 0, 0);
        }
        vkCmdEndRendering(cmd);
      });
  return out;
}

}  // namespace morgana::ocean
