#include "scene_renderer.hpp"

#include "morgana/scene/renderer.hpp"

namespace morgana::demo {

SceneRenderer::SceneRenderer(Context& ctx, uint32_t frames_in_flight) {
  scene::RendererOptions options;
  options.frames_in_flight = frames_in_flight;
  options.table_builds = scene::TableBuilds::asynchronous;  // a new eye height never stalls a frame
  options.on_error = [errors = errors_](const std::string& message) { errors->push_back(message); };
  renderer_ = std::make_unique<scene::Renderer>(ctx, options);
}

void SceneRenderer::finish(uint64_t frames_submitted) {
  renderer_->frames_completed(frames_submitted);
  renderer_.reset();  // before the Vulkan objects the demo destroys next, and before the Context
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::set_scene(const scene::Scene& scene) { renderer_->set_scene(scene); }

void SceneRenderer::record_picture(VkCommandBuffer cmd, const ImageRef& image, const NextUse& next,
                                   const FrameInfo& frame, bool time) {
  scene::FrameTarget target;
  target.image = image;
  target.layout_before = VK_IMAGE_LAYOUT_UNDEFINED;
  target.layout_after = next.layout;
  target.next_stage = next.stage;
  target.next_access = next.access;
  renderer_->record(cmd, target, frame, time);
}

void SceneRenderer::record_radiance(VkCommandBuffer cmd, const ImageRef& image, const FrameInfo& frame) {
  scene::FrameTarget target;
  target.image = image;
  target.layout_after = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  target.next_stage = VK_PIPELINE_STAGE_2_COPY_BIT;
  target.next_access = VK_ACCESS_2_TRANSFER_READ_BIT;
  target.hdr_output = true;
  renderer_->record(cmd, target, frame);  // a second view of the frame
}

void SceneRenderer::frames_completed(uint64_t count) { renderer_->frames_completed(count); }

std::vector<PassTime> SceneRenderer::completed_timings() { return renderer_->report(true).timings; }

std::vector<std::string> SceneRenderer::take_errors() {
  std::vector<std::string> taken;
  taken.swap(*errors_);
  return taken;
}

}  // namespace morgana::demo
