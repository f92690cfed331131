#include "morgana/scene/renderer.hpp"

#include <functional>
#include <iostream>

#include "frame_graph.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/vk_check.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/scene/quality.hpp"

namespace morgana::scene {

struct Renderer::Impl {
  Context& ctx;
  RendererOptions options;
  Scene given_scene;
  Scene scene;  // given_scene with its quality preset applied: what is drawn
  std::optional<PreparedScene> prepared;
  Executor executor;
  FrameModules modules;
  // Per frame in flight: the scene's (or the whole frame's) passes and the display half's of a split frame.
  std::vector<std::unique_ptr<GpuTimer>> timers, display_timers;
  std::vector<uint64_t> timed_frame, display_timed_frame;  // the frame each timer holds
  FrameReport report;
  std::optional<morgana::Camera> last_camera;  // the last recorded view's (lighting())
  uint64_t report_frame = 0;
  bool report_timed = false;
  Impl(Context& c, const RendererOptions& o) : ctx(c), options(o), executor(c), modules(c) {
    for (uint32_t i = 0; i < options.frames_in_flight; ++i) {
      timers.push_back(std::make_unique<GpuTimer>(c, 64));
      display_timers.push_back(std::make_unique<GpuTimer>(c, 16));
    }
    timed_frame.assign(options.frames_in_flight, 0);
    display_timed_frame.assign(options.frames_in_flight, ~uint64_t(0));
  }
  void error(const std::string& message) const {
    if (options.on_error)
      options.on_error(message);
    else
      std::cerr << "morgana: " << message << "\n";
  }
  // Reports `message` and records instead the graph `clear` builds and binds: defined images in the layouts the
  // host asked for.
  void skip(VkCommandBuffer cmd, const std::string& message, const std::function<void(graph::Graph&)>& clear);
  void skip(VkCommandBuffer cmd, const FrameTarget& target, const std::string& message);
  void skip_scene(VkCommandBuffer cmd, const SceneTarget& target, const std::string& message);
  // Records the scene's (or the whole frame's) plan with its per-slot timer.
  void record_view(VkCommandBuffer cmd, const graph::Graph& g, const graph::Plan& plan, const FrameInfo& frame,
                   bool time);
  const PreparedScene& prepared_scene() const {
    if (!prepared) throw InputError("Renderer: set_scene() before record()");
    return *prepared;
  }
  // Checks the frame against the frames in flight and starts it; the refraction table of the eye height.
  std::shared_ptr<const atmosphere::RefractionTable> begin_view(const FrameInfo& frame, double eye_height_m);
  // Records the compiled graph; a failure part-way goes to on_error.
  void execute(VkCommandBuffer cmd, const graph::Graph& g, const graph::Plan& plan, GpuTimer* timer);
  void note_plan(const graph::Graph& g, const graph::Plan& plan);
};

std::shared_ptr<const atmosphere::RefractionTable> Renderer::Impl::begin_view(const FrameInfo& frame,
                                                                             double eye_height_m) {
  if (frame.index >= frame.frames_completed + options.frames_in_flight)
    throw InputError("FrameInfo: frame " + std::to_string(frame.index) + " with " +
                     std::to_string(frame.frames_completed) + " completed is more than frames_in_flight (" +
                     std::to_string(options.frames_in_flight) + ") in flight");
  ctx.frames().begin(frame);
  return modules.tables.get(eye_height_m, options.table_builds == TableBuilds::blocking);
}

void Renderer::Impl::note_plan(const graph::Graph& g, const graph::Plan& plan) {
  for (const graph::PlannedPass& p : plan.passes) report.executed_passes.push_back(g.pass_name(p.pass));
  for (graph::PassId id : plan.culled) report.culled_passes.push_back(g.pass_name(id));
}

void Renderer::Impl::execute(VkCommandBuffer cmd, const graph::Graph& g, const graph::Plan& plan, GpuTimer* timer) {
  try {
    executor.execute(cmd, g, plan, timer);
  } catch (const std::exception& e) {
    error(std::string("recording failed part-way (the command buffer must not be submitted): ") + e.what());
  }
  ctx.frames().mark_recorded();
}

Renderer::Renderer(Context& ctx, const RendererOptions& options) {
  require_range("RendererOptions::frames_in_flight", options.frames_in_flight, 1, 4);
  impl_ = std::make_unique<Impl>(ctx, options);
}

Renderer::~Renderer() {
  const FrameLoop& frames = impl_->ctx.frames();
  if (frames.any_recorded() && !frames.completed(frames.last_recorded()))
    impl_->error("Renderer destroyed while frame " + std::to_string(frames.last_recorded()) +
                 " may still be in flight (frames completed: " + std::to_string(frames.frame().frames_completed) +
                 "): wait for the host's fences and call frames_completed() before destroying it");
}

void Renderer::set_scene(const Scene& scene) {
  Scene drawn = with_quality(scene, scene_quality(scene, device_quality(impl_->ctx)));
  PreparedScene prepared = prepare(drawn, impl_->prepared ? &*impl_->prepared : nullptr);  // throws first
  impl_->modules.tables.set_inputs(prepared.profile, prepared.table_settings);
  // The sea's shading pipeline is compiled here, not in the first record() that draws it.
  if (drawn.ocean.enabled) impl_->modules.surface.prepare(drawn.ocean.shading == "pixel", drawn.ocean.sky_taps);
  impl_->given_scene = scene;
  impl_->scene = std::move(drawn);
  impl_->prepared = std::move(prepared);
}

const Scene& Renderer::scene() const { return impl_->given_scene; }
const Scene& Renderer::drawn_scene() const { return impl_->scene; }

namespace {
void require_scene_target(const SceneTarget& t) {
  if (t.hdr.format != VK_FORMAT_R16G16B16A16_SFLOAT)
    throw InputError("SceneTarget::hdr: format " + std::to_string(int(t.hdr.format)) +
                     " is not VK_FORMAT_R16G16B16A16_SFLOAT");
  if (t.depth.format != ocean::kSurfaceDepthFormat)
    throw InputError("SceneTarget::depth: format " + std::to_string(int(t.depth.format)) +
                     " is not VK_FORMAT_D32_SFLOAT");
  if (t.hdr.extent.width != t.depth.extent.width || t.hdr.extent.height != t.depth.extent.height)
    throw InputError("SceneTarget: the depth image (" + std::to_string(t.depth.extent.width) + "x" +
                     std::to_string(t.depth.extent.height) + ") is not the HDR image's size (" +
                     std::to_string(t.hdr.extent.width) + "x" + std::to_string(t.hdr.extent.height) + ")");
  if (t.foam.image != VK_NULL_HANDLE &&
      (t.foam.format != ocean::kFoamFormat || t.foam.extent.width != t.hdr.extent.width ||
       t.foam.extent.height != t.hdr.extent.height))
    throw InputError("SceneTarget::foam: format " + std::to_string(int(t.foam.format)) + ", " +
                     std::to_string(t.foam.extent.width) + "x" + std::to_string(t.foam.extent.height) +
                     "; it must be VK_FORMAT_R8_UNORM and the HDR image's size (" + std::to_string(t.hdr.extent.width) +
                     "x" + std::to_string(t.hdr.extent.height) + ")");
  if (t.depth_holds_host_geometry &&
      (t.hdr_layout_before == VK_IMAGE_LAYOUT_UNDEFINED || t.depth_layout_before == VK_IMAGE_LAYOUT_UNDEFINED))
    throw InputError("SceneTarget: depth_holds_host_geometry, but hdr_layout_before or depth_layout_before is "
                     "UNDEFINED (the host's geometry would be discarded): give the layouts the host left them in");
}

SceneImages import_scene_target(graph::Graph& g, const SceneTarget& t) {
  const auto initial = [](VkImageLayout layout) {
    return graph::ImportState{uint32_t(layout), graph::kStageAllCommands,
                              layout == VK_IMAGE_LAYOUT_UNDEFINED ? graph::kAccessNone : graph::kAccessMemoryWrite};
  };
  SceneImages images;
  images.hdr = g.import_image("scene hdr", {t.hdr.extent.width, t.hdr.extent.height, uint32_t(t.hdr.format)},
                              initial(t.hdr_layout_before),
                              {uint32_t(t.hdr_layout_after), t.next_stage, t.next_access});
  images.depth = g.import_image("scene depth", {t.depth.extent.width, t.depth.extent.height, uint32_t(t.depth.format)},
                                initial(t.depth_layout_before),
                                {uint32_t(t.depth_layout_after), t.next_stage, t.next_access});
  images.depth_wanted = true;
  images.host_geometry = t.depth_holds_host_geometry;
  if (t.foam.image != VK_NULL_HANDLE)
    images.foam = g.import_image("scene foam", {t.foam.extent.width, t.foam.extent.height, uint32_t(t.foam.format)},
                                 initial(VK_IMAGE_LAYOUT_UNDEFINED),
                                 {uint32_t(t.foam_layout_after), graph::kStageAllCommands, graph::kAccessMemoryRead});
  return images;
}

graph::ImageHandle import_display_source(graph::Graph& g, const DisplaySource& s) {
  return g.import_image("display hdr", {s.hdr.extent.width, s.hdr.extent.height, uint32_t(s.hdr.format)},
                        {uint32_t(s.layout_before), s.stage_before, s.access_before},
                        {uint32_t(s.layout_after), graph::kStageAllCommands, graph::kAccessMemoryRead});
}
}  // namespace

void Renderer::Impl::skip(VkCommandBuffer cmd, const std::string& message,
                          const std::function<void(graph::Graph&)>& clear) {
  error(message);
  report = {};
  report.skipped = true;
  report.error = message;
  try {
    graph::Graph g;
    clear(g);
    executor.execute(cmd, g, g.compile());
  } catch (const std::exception& e) {
    error(std::string("the skipped frame could not be cleared: ") + e.what());
  }
}

void Renderer::Impl::skip_scene(VkCommandBuffer cmd, const SceneTarget& target, const std::string& message) {
  // Black colour, depth at the far value (when it matches the colour image; a mismatched one is what the error is
  // about).
  skip(cmd, message, [&](graph::Graph& g) {
    const SceneImages images = import_scene_target(g, target);
    const bool reversed = target.camera && target.camera->reversed_z;
    const bool depth_matches = target.depth.extent.width == target.hdr.extent.width &&
                               target.depth.extent.height == target.hdr.extent.height &&
                               target.depth.format == ocean::kSurfaceDepthFormat;
    const bool foam_matches = images.foam.valid() && target.foam.format == ocean::kFoamFormat &&
                              target.foam.extent.width == target.hdr.extent.width &&
                              target.foam.extent.height == target.hdr.extent.height;
    graph::ImageHandle hdr = images.hdr, depth = images.depth, foam = images.foam;
    g.add_pass("skipped frame", graph::PassKind::Graphics,
               [&](graph::PassBuilder& b) {
                 hdr = b.write(hdr, graph::Use::ColorAttachment);
                 if (depth_matches) depth = b.write(depth, graph::Use::DepthAttachment);
                 if (foam_matches) foam = b.write(foam, graph::Use::ColorAttachment);
               },
               [hdr, depth, foam, reversed, depth_matches, foam_matches](const graph::PassContext& pc) {
                 const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
                 const float far_value = reversed ? 0.0f : 1.0f;
                 begin_rendering(recording(pc).cmd, image(pc, hdr), black, depth_matches ? &image(pc, depth) : nullptr,
                                 &far_value, false, foam_matches ? &image(pc, foam) : nullptr);
                 vkCmdEndRendering(recording(pc).cmd);
               });
    executor.bind(images.hdr, target.hdr);
    executor.bind(images.depth, target.depth);
    if (images.foam.valid()) executor.bind(images.foam, target.foam);
  });
}

void Renderer::Impl::skip(VkCommandBuffer cmd, const FrameTarget& target, const std::string& message) {
  // A black picture.
  skip(cmd, message, [&](graph::Graph& g) {
    graph::ImageHandle output = import_target(g, target);
    g.add_pass("skipped frame", graph::PassKind::Graphics,
               [&](graph::PassBuilder& b) { output = b.write(output, graph::Use::ColorAttachment); },
               [output](const graph::PassContext& pc) {
                 const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
                 begin_rendering(recording(pc).cmd, image(pc, output), black);
                 vkCmdEndRendering(recording(pc).cmd);
               });
    executor.bind(output, target.image);
  });
}

void Renderer::Impl::record_view(VkCommandBuffer cmd, const graph::Graph& g, const graph::Plan& plan,
                                 const FrameInfo& frame, bool time) {
  const size_t slot = frame.index % timers.size();
  timed_frame[slot] = frame.index;
  report_frame = frame.index;
  report_timed = time;
  execute(cmd, g, plan, time ? timers[slot].get() : nullptr);
}

void Renderer::record(VkCommandBuffer cmd, const FrameTarget& target, const FrameInfo& frame, bool time) {
  Impl& m = *impl_;
  graph::Graph g;
  graph::Plan plan;
  try {
    const morgana::Camera camera = view_camera(m.scene, m.prepared_scene(), target.image.extent, target.camera);
    const auto table = m.begin_view(frame, camera.position.z);
    m.last_camera = camera;
    const graph::ImageHandle output = import_target(g, target);
    m.report = {};
    const SceneImages images = build_scene(g, m.executor, m.modules, m.scene, *m.prepared, table, camera,
                                           transient_scene_images(g, target.image.extent), m.report);
    build_display(g, m.executor, m.modules, m.scene, *m.prepared, images.hdr, output, target);
    plan = g.compile();
    m.note_plan(g, plan);
    m.executor.bind(output, target.image);
  } catch (const std::exception& e) {
    m.skip(cmd, target, e.what());
    m.ctx.frames().mark_recorded();
    return;
  }
  m.record_view(cmd, g, plan, frame, time);
}

void Renderer::record_scene(VkCommandBuffer cmd, const SceneTarget& target, const FrameInfo& frame, bool time) {
  Impl& m = *impl_;
  graph::Graph g;
  graph::Plan plan;
  SceneImages images;
  try {
    require_scene_target(target);
    const morgana::Camera camera = view_camera(m.scene, m.prepared_scene(), target.hdr.extent, target.camera);
    const auto table = m.begin_view(frame, camera.position.z);
    m.last_camera = camera;
    m.report = {};
    images = import_scene_target(g, target);
    // The imports carry the results.
    build_scene(g, m.executor, m.modules, m.scene, *m.prepared, table, camera, images, m.report);
    plan = g.compile();
    m.note_plan(g, plan);
    m.executor.bind(images.hdr, target.hdr);
    m.executor.bind(images.depth, target.depth);
    if (images.foam.valid()) m.executor.bind(images.foam, target.foam);
  } catch (const std::exception& e) {
    m.skip_scene(cmd, target, e.what());
    m.ctx.frames().mark_recorded();
    return;
  }
  m.record_view(cmd, g, plan, frame, time);
}

void Renderer::record_display(VkCommandBuffer cmd, const DisplaySource& source, const FrameTarget& target,
                              const FrameInfo& frame, bool time) {
  Impl& m = *impl_;
  graph::Graph g;
  graph::Plan plan;
  graph::ImageHandle hdr;
  try {
    if (!m.prepared) throw InputError("Renderer: set_scene() before record_display()");
    m.ctx.frames().begin(frame);
    if (source.hdr.extent.width != target.image.extent.width || source.hdr.extent.height != target.image.extent.height)
      throw InputError("DisplaySource: the HDR image (" + std::to_string(source.hdr.extent.width) + "x" +
                       std::to_string(source.hdr.extent.height) + ") is not the target's size (" +
                       std::to_string(target.image.extent.width) + "x" + std::to_string(target.image.extent.height) + ")");
    hdr = import_display_source(g, source);
    const graph::ImageHandle output = import_target(g, target);
    build_display(g, m.executor, m.modules, m.scene, *m.prepared, hdr, output, target);
    plan = g.compile();
    m.executor.bind(hdr, source.hdr);
    m.executor.bind(output, target.image);
  } catch (const std::exception& e) {
    m.skip(cmd, target, e.what());
    m.ctx.frames().mark_recorded();
    return;
  }
  const size_t slot = frame.index % m.display_timers.size();
  m.display_timed_frame[slot] = frame.index;
  m.execute(cmd, g, plan, time ? m.display_timers[slot].get() : nullptr);
}

double Renderer::pre_exposure() const { return impl_->prepared ? impl_->prepared->pre_exposure : 1.0; }

tonemap::Stats Renderer::exposure() const { return impl_->modules.tonemapper.stats(); }

FrameLighting Renderer::lighting() const {
  const Impl& m = *impl_;
  if (!m.prepared) throw InputError("Renderer: set_scene() before lighting()");
  if (!m.modules.table || !m.last_camera) return frame_lighting(m.scene);
  const SunPosition sun = sun_position(m.scene);
  const sun::ApparentBox box =
      m.modules.sun.apparent_extent({m.last_camera->gpu(), sun.elevation, sun.azimuth, m.scene.sky.turbidity});
  Scene viewed = m.scene;
  viewed.camera.height_m = m.last_camera->position.z;  // the host's camera, when it gave one
  return frame_lighting(viewed, *m.modules.table, &box);
}

void Renderer::record(VkCommandBuffer cmd, const FrameTarget& target, bool time) {
  FrameLoop& frames = impl_->ctx.frames();
  if (frames.any_recorded() && !frames.completed(frames.last_recorded())) frames.complete_all();  // the caller waited
  record(cmd, target, frames.frame(), time);
}

void Renderer::frames_completed(uint64_t count) {
  FrameLoop& frames = impl_->ctx.frames();
  frames.begin({std::max(frames.frame().index, count), std::max(frames.frame().frames_completed, count)});
}

void Renderer::wait_ready() {
  if (!impl_->prepared) throw InputError("Renderer: set_scene() before wait_ready()");
  if (impl_->options.table_builds == TableBuilds::blocking) return;  // record() builds the exact table itself
  impl_->modules.tables.wait_quantized(impl_->scene.camera.height_m);
}

const FrameReport& Renderer::report(bool read_timings) {
  Impl& m = *impl_;
  const size_t slot = m.report_frame % m.timers.size();
  if (read_timings && m.report_timed && m.ctx.frames().completed(m.report_frame) &&
      m.timed_frame[slot] == m.report_frame) {
    m.report.timings = m.timers[slot]->results();
    if (m.display_timed_frame[slot] == m.report_frame)
      for (PassTime& t : m.display_timers[slot]->results())
        m.report.timings.push_back({t.name == "frame" ? "display" : t.name, t.ms});
  }
  return m.report;
}

}  // namespace morgana::scene
