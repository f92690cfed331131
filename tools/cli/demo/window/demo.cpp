#include "demo.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "controls.hpp"
#include "frame_slots.hpp"
#include "frame_stats.hpp"
#include "hdr_capture.hpp"
#include "image_io.hpp"
#include "imgui_layer.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_check.hpp"
#include "resize_test.hpp"
#include "scene_edit.hpp"
#include "scene_panel.hpp"
#include "scene_renderer.hpp"
#include "screenshot.hpp"
#include "swapchain.hpp"
#include "window.hpp"

namespace morgana::demo {

namespace {
using Clock = std::chrono::steady_clock;
// Frames recorded before the host waits for the oldest: the CPU records frame n while the GPU runs n-1 and n-2.
constexpr uint32_t kFramesInFlight = 3;
constexpr double kFixedStep_s = 1.0 / 30.0;  // simulated time per frame with --frames: reproducible test frames
constexpr double kTitleInterval_s = 0.25;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
bool env_flag(const char* name) {
  const char* value = std::getenv(name);
  return value && *value && std::string(value) != "0";
}
std::string size_text(VkExtent2D e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

// The window's surface, destroyed before the instance (the context) goes.
struct Surface {
  Context& ctx;
  VkSurfaceKHR handle;
  ~Surface() { vkDestroySurfaceKHR(ctx.instance(), handle, nullptr); }
};

// What a frame in flight writes to files once its fence has signalled.
struct Captures {
  std::unique_ptr<Screenshot> png;
  std::unique_ptr<Screenshot> window;  // with the panel
  std::unique_ptr<HdrCapture> exr;
};

class Demo {
 public:
  Demo(Context& ctx, Window& window, VkSurfaceKHR surface, const scene::Scene& scene, const Options& options)
      : ctx_(ctx), window_(window), surface_(surface), scene_(scene), options_(options),
        slots_(ctx, kFramesInFlight), captures_(kFramesInFlight),
        imgui_(std::make_unique<ImGuiLayer>(ctx, window.handle(), kFramesInFlight)),
        renderer_(std::make_unique<SceneRenderer>(ctx, kFramesInFlight)), panel_visible_(!options.hide_panel),
        time_origin_s_(scene.time_s) {
    if (options.resize_test) resize_test_.emplace(VkExtent2D{scene.width, scene.height});
    for (const std::string& text : options.set) scripted_edits_.push_back(parse_edit(text));
    renderer_->set_scene(framed(scene_, {scene.width, scene.height}));
  }
  // The teardown contract: every submitted frame waited for, the renderer told and destroyed, then the Vulkan
  // objects that frames used.
  ~Demo() {
    try {
      wait_all();
      renderer_->finish(frame_);  // frames_completed(all), then the Renderer is destroyed
      VK_CHECK(vkDeviceWaitIdle(ctx_.device()));  // presentation may still hold the swapchain's semaphores
    } catch (const std::exception& e) {
      std::cerr << "demo teardown: " << e.what() << "\n";
    }
    imgui_.reset();
    destroy(ctx_, swapchain_);
  }

  void run();
  std::string summary() const;

 private:
  bool handle_keys();  // false: quit
  bool recreate_swapchain();  // false: minimised, nothing to draw into
  bool draw_frame(const std::string& png_path, const std::string& exr_path);  // false: swapchain out of date
  void edit_scene(const SceneEdit& edit);  // a panel widget's or --set's edit, through set_scene
  bool try_scene(const scene::Scene& candidate, const std::string& what);
  scene::Scene framed(const scene::Scene& s, VkExtent2D extent) const;  // at this frame's time and size
  double scene_time() const;
  bool last_frame() const {  // the frame about to be drawn ends the run
    return options_.frames && frame_ + 1 >= options_.frames && (!resize_test_ || resize_test_->finished());
  }
  void wait_for(FrameSlot& slot);
  void poll_in_flight();
  void wait_all();
  void save_captures(const FrameSlot& slot);
  void read_timings();
  std::string title() const;

  Context& ctx_;
  Window& window_;
  VkSurfaceKHR surface_;
  scene::Scene scene_;  // the scene the renderer accepted last (its time and size are set per frame)
  Options options_;
  FrameSlots slots_;
  std::vector<Captures> captures_;  // per slot
  Swapchain swapchain_;
  std::unique_ptr<ImGuiLayer> imgui_;
  std::unique_ptr<SceneRenderer> renderer_;
  const char* stale_ = "first frame";  // why the swapchain must be (re)created before the next frame; null: fresh
  uint32_t recreations_ = 0;
  std::optional<ResizeTest> resize_test_;
  uint64_t frame_ = 0;  // frames submitted
  bool panel_visible_;
  std::vector<SceneEdit> scripted_edits_;  // --set
  std::string error_;                      // the last refused change or renderer error, shown in the panel
  std::vector<PassTime> timings_;          // of the newest completed frame whose times were read
  double time_origin_s_;                   // scene time at frame time_origin_frame_ / clock time_origin_
  uint64_t time_origin_frame_ = 0;
  Clock::time_point time_origin_ = Clock::now();
  Clock::time_point last_present_ = time_origin_, last_title_ = time_origin_;
  std::string pending_png_, pending_exr_;  // asked for by a key or the panel
  int capture_number_ = 0;
  FrameStats title_stats_, total_stats_;
  std::string frame_time_;  // the mean frame interval of the title's last period
};

void Demo::run() {
  while (true) {
    window_.poll_events();
    if (window_.should_close() || !handle_keys()) break;
    if (window_.take_resized() && !(resize_test_ && resize_test_->ignore_window_event())) stale_ = "window resized";
    if (stale_ && !recreate_swapchain()) {
      window_.wait_events();
      continue;
    }
    const bool last = last_frame();
    const std::string png = last && !options_.screenshot.empty() ? options_.screenshot : pending_png_;
    const std::string exr = last && !options_.exr.empty() ? options_.exr : pending_exr_;
    if (!draw_frame(png, exr)) continue;
    if (png == pending_png_) pending_png_.clear();
    if (exr == pending_exr_) pending_exr_.clear();
    if (resize_test_)
      if (std::optional<VkExtent2D> size = resize_test_->after_frame(swapchain_.extent)) window_.request_size(*size);
    if (last) break;
    if (seconds(Clock::now() - last_title_) >= kTitleInterval_s) {
      window_.set_title(title());
      frame_time_ = title_stats_.interval_summary();
      title_stats_.clear();
      last_title_ = Clock::now();
    }
  }
  wait_all();  // the last frames' captures are written here, where an error still reaches the caller
}

bool Demo::handle_keys() {
  const std::vector<KeyPress> presses = window_.take_key_presses();
  if (imgui_->wants_keyboard()) return true;  // typed into a panel field
  for (const KeyPress& press : presses) {
    switch (press.key) {
      case Key::quit: return false;
      case Key::panel: panel_visible_ = !panel_visible_; break;
      case Key::screenshot:
        if (swapchain_.transfer_src)
          pending_png_ = next_screenshot_name(capture_number_);
        else
          std::cout << "screenshot: this device's swapchain images cannot be copied\n";
        break;
      default: {
        scene::Scene candidate = scene_;
        const std::string change = apply(press, candidate);
        if (try_scene(candidate, change)) std::cout << change << "\n";
      }
    }
  }
  return true;
}

scene::Scene Demo::framed(const scene::Scene& s, VkExtent2D extent) const {
  scene::Scene f = s;
  f.width = extent.width;
  f.height = extent.height;
  f.time_s = scene_time();
  return f;
}

double Demo::scene_time() const {
  if (options_.frames) return time_origin_s_ + double(frame_ - time_origin_frame_) * kFixedStep_s;
  return time_origin_s_ + seconds(Clock::now() - time_origin_);
}

bool Demo::try_scene(const scene::Scene& candidate, const std::string& what) {
  const VkExtent2D extent = swapchain_.handle ? swapchain_.extent : VkExtent2D{scene_.width, scene_.height};
  try {
    renderer_->set_scene(framed(candidate, extent));
  } catch (const InputError& e) {  // the renderer keeps the previous scene
    error_ = what + " refused: " + e.what();
    std::cout << "panel: " << error_ << "\n";
    return false;
  }
  scene_ = candidate;
  error_.clear();
  return true;
}

void Demo::edit_scene(const SceneEdit& edit) {
  scene::Scene candidate = scene_;
  try {
    apply_edit(candidate, edit);
  } catch (const InputError& e) {
    error_ = describe(edit) + " refused: " + e.what();
    std::cout << "panel: " << error_ << "\n";
    return;
  }
  if (!try_scene(candidate, describe(edit))) return;
  std::cout << "panel: " << describe(edit) << "\n";
  // The picture's size follows the window, its time the clock: these keys move them.
  if (edit.key == "width" || edit.key == "height") window_.request_size({scene_.width, scene_.height});
  if (edit.key == "time_s") {
    time_origin_s_ = scene_.time_s;
    time_origin_frame_ = frame_;
    time_origin_ = Clock::now();
  }
}

bool Demo::recreate_swapchain() {
  const VkExtent2D size = surface_extent(ctx_, surface_, window_.framebuffer_size());
  if (size.width == 0 || size.height == 0) return false;  // minimised: keep the old swapchain until restored
  // Waiting is fine here (not in the steady path): no frame may still use the old images or the panel's
  // framebuffers, and presentation may still hold the old swapchain's semaphores.
  wait_all();
  VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  const bool first = swapchain_.handle == VK_NULL_HANDLE;
  swapchain_ = create_swapchain(ctx_, surface_, size, first ? nullptr : &swapchain_);
  imgui_->set_swapchain(swapchain_);
  if (!first) ++recreations_;
  std::cout << "swapchain " << size_text(swapchain_.extent) << " " << format_name(swapchain_.format) << " "
            << present_mode_name(swapchain_.present_mode) << ", " << swapchain_.images.size() << " images (" << stale_
            << ")\n";
  if (!options_.screenshot.empty() && !swapchain_.transfer_src)
    throw Error("--screenshot: this device's swapchain images cannot be copied (no TRANSFER_SRC usage)");
  stale_ = nullptr;
  last_present_ = Clock::now();  // the recreation is not a frame time
  return true;
}

void Demo::save_captures(const FrameSlot& slot) {
  Captures& c = captures_[slot.frame % captures_.size()];
  if (c.png) {
    c.png->save();
    std::cout << "wrote " << c.png->path() << "\n";
  }
  if (c.window) {
    c.window->save();
    std::cout << "wrote " << c.window->path() << " (the window, panel included)\n";
  }
  if (c.exr) {
    c.exr->save();
    std::cout << "wrote " << c.exr->path() << "\n";
  }
  c = {};
}

void Demo::wait_for(FrameSlot& slot) {
  if (!slot.in_flight) return;
  slots_.wait(slot);
  save_captures(slot);
}

// Frames that completed meanwhile, oldest first, without blocking.
void Demo::poll_in_flight() {
  for (uint64_t f = slots_.frames_completed(); f < frame_; ++f) {
    FrameSlot& slot = slots_.of_frame(f);
    if (!slots_.poll(slot)) return;
    save_captures(slot);
  }
}

void Demo::wait_all() {
  for (uint64_t f = slots_.frames_completed(); f < frame_; ++f) wait_for(slots_.of_frame(f));
}

// The renderer holds the pass times of the frame it recorded last; they are readable once that frame has completed
// (seen here without waiting: on a GPU-bound frame loop that is seldom, so the panel shows the newest it got).
void Demo::read_timings() {
  if (frame_ == 0 || slots_.frames_completed() < frame_) return;
  renderer_->frames_completed(slots_.frames_completed());
  std::vector<PassTime> timings = renderer_->completed_timings();
  if (timings.empty()) return;
  title_stats_.add_gpu(timings);
  total_stats_.add_gpu(timings);
  timings_ = std::move(timings);
}

bool Demo::draw_frame(const std::string& png_path, const std::string& exr_path) {
  FrameSlot& slot = slots_.of_frame(frame_);
  // Frame n - 3: its command buffer, acquire semaphore, captures and the panel's vertex buffers are free again.
  wait_for(slot);
  poll_in_flight();
  read_timings();
  uint32_t index = 0;
  const VkResult acquired =
      vkAcquireNextImageKHR(ctx_.device(), swapchain_.handle, UINT64_MAX, slot.image_acquired, VK_NULL_HANDLE, &index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {  // nothing acquired, the semaphore stays unsignalled
    stale_ = "acquire: out of date";
    return false;
  }
  // SUBOPTIMAL still acquired the image (its semaphore will signal): draw and present it, then recreate.
  if (acquired == VK_SUBOPTIMAL_KHR)
    stale_ = "acquire: suboptimal";
  else
    VK_CHECK(acquired);

  // The panel, and the edits of its widgets (or --set's) applied to this frame.
  imgui_->begin_frame();
  const std::string frame_time = frame_time_.empty() ? total_stats_.interval_summary() : frame_time_;
  const scene::Scene shown = framed(scene_, swapchain_.extent);  // the panel shows this frame's time and size
  const PanelActions actions = panel_visible_ ? draw_scene_panel({shown, timings_, frame_time, error_}) : PanelActions{};
  if (frame_ == options_.set_after)
    for (const SceneEdit& edit : scripted_edits_) edit_scene(edit);
  for (const SceneEdit& edit : actions.edits) edit_scene(edit);
  if (actions.screenshot) pending_png_ = next_screenshot_name(capture_number_);
  if (actions.exr) pending_exr_ = next_screenshot_name(capture_number_, "exr");
  if (actions.hide) panel_visible_ = false;

  renderer_->set_scene(framed(scene_, swapchain_.extent));  // accepted before: only its time and size are new
  const ImageRef& image = swapchain_.images[index];
  Captures captures;
  if (!png_path.empty() && swapchain_.transfer_src) captures.png = std::make_unique<Screenshot>(ctx_, image, png_path);
  if (!exr_path.empty()) captures.exr = std::make_unique<HdrCapture>(ctx_, swapchain_.extent, exr_path);
  if (last_frame() && !options_.window_screenshot.empty() && swapchain_.transfer_src)
    captures.window = std::make_unique<Screenshot>(ctx_, image, options_.window_screenshot, Screenshot::Of::window);

  VK_CHECK(vkResetFences(ctx_.device(), 1, &slot.done));
  VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(slot.cmd, &begin));
  const FrameInfo info{frame_, slots_.frames_completed()};
  // The radiance view first: the renderer's report (and its pass times) is of the view recorded last.
  if (captures.exr) {
    renderer_->record_radiance(slot.cmd, captures.exr->image(), info);
    captures.exr->record(slot.cmd);
  }
  const NextUse to_panel{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
  const NextUse to_copy{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                        VK_ACCESS_2_TRANSFER_READ_BIT};
  renderer_->record_picture(slot.cmd, image, captures.png ? to_copy : to_panel, info, true);
  if (captures.png) captures.png->record(slot.cmd);  // then on to the panel's pass
  imgui_->record(slot.cmd, index);                    // leaves the image in PRESENT_SRC_KHR
  if (captures.window) captures.window->record(slot.cmd);
  VK_CHECK(vkEndCommandBuffer(slot.cmd));
  for (const std::string& e : renderer_->take_errors()) {
    error_ = "renderer: " + e;
    std::cerr << error_ << "\n";
  }

  // The image's first use (the renderer's barrier out of UNDEFINED) waits for the acquire at colour output.
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = slot.image_acquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain_.render_finished[index];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd.commandBuffer = slot.cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &submit, slot.done));
  slots_.submitted(slot, frame_);
  captures_[frame_ % captures_.size()] = std::move(captures);

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &swapchain_.render_finished[index];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_.handle;
  present.pImageIndices = &index;
  const VkResult presented = vkQueuePresentKHR(ctx_.queue(), &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
    stale_ = presented == VK_SUBOPTIMAL_KHR ? "present: suboptimal" : "present: out of date";
  else
    VK_CHECK(presented);

  const Clock::time_point now = Clock::now();
  const double interval_ms = 1000.0 * seconds(now - last_present_);
  title_stats_.add_interval(interval_ms);
  total_stats_.add_interval(interval_ms);
  last_present_ = now;
  ++frame_;
  return true;
}

std::string Demo::title() const {
  char sky[160];
  std::snprintf(sky, sizeof sky, "sun %.2f° T %.1f %s wind %.0f m/s %s EV %+.1f%s", scene_.sun.elevation_deg,
                scene_.sky.turbidity, scene_.atmosphere.profile.c_str(), scene_.ocean.wind_speed_mps,
                scene_.tonemap.op.c_str(), scene_.tonemap.ev, scene_.tonemap.auto_exposure ? " auto" : "");
  return "morgana demo | " + scene_.name + " " + size_text(swapchain_.extent) + " | " + title_stats_.summary() + " | " + sky;
}

std::string Demo::summary() const {
  std::string line = "demo: " + std::to_string(total_stats_.frames()) + " frames (" + std::to_string(kFramesInFlight) +
                     " in flight, pass times read for " + std::to_string(total_stats_.timed_frames()) +
                     "), last at " + size_text(swapchain_.extent) + ": " + total_stats_.summary() + "; " +
                     std::to_string(recreations_) + " swapchain recreations";
  if (resize_test_) line += "; resize test: " + std::to_string(resize_test_->resizes()) + " resizes reached the swapchain";
  return line;
}

void print_validation(const Context& ctx) {
  const ValidationCounts counts = ctx.validation_counts();
  for (const std::string& message : counts.messages) std::cerr << "validation: " << message << "\n";
  std::cout << "validation: " << counts.errors << " errors, " << counts.warnings << " warnings\n";
}
}  // namespace

void run(const Options& o) {
  scene::Scene scene = scene::load_scene(o.scene);
  if (o.quality) scene.quality = o.quality;  // absent from both: the renderer's auto
  if (o.width) {
    require_range("--width", o.width, 16, 8192);
    scene.width = o.width;
  }
  if (o.height) {
    require_range("--height", o.height, 16, 8192);
    scene.height = o.height;
  }
  Options options = o;
  // A --set the scene table refuses fails before the window opens; what only the renderer can judge (a profile
  // file, the compensation range with auto exposure) is refused in the panel, as a widget's edit would be.
  scene::Scene probe = scene;
  for (const std::string& text : o.set) {
    try {
      apply_edit(probe, parse_edit(text));
    } catch (const InputError& e) {
      throw InputError("--set " + text + ": " + e.what());
    }
  }
  if (!o.screenshot.empty()) {
    if (io::image_kind(o.screenshot) != "png") throw InputError("--screenshot " + o.screenshot + ": must be a .png file");
    io::check_writable(o.screenshot);
  }
  if (!o.exr.empty()) {
    if (io::image_kind(o.exr) != "exr") throw InputError("--exr " + o.exr + ": must be an .exr file");
    io::check_writable(o.exr);
  }
  if (!o.window_screenshot.empty()) {
    if (io::image_kind(o.window_screenshot) != "png")
      throw InputError("--window-screenshot " + o.window_screenshot + ": must be a .png file");
    io::check_writable(o.window_screenshot);
  }
  if ((!o.screenshot.empty() || !o.exr.empty() || !o.window_screenshot.empty() || o.resize_test) && !options.frames)
    options.frames = 1;
  if (!o.set.empty() && options.frames && o.set_after >= options.frames)
    throw InputError("--set-after " + std::to_string(o.set_after) + ": must be below --frames (" +
                     std::to_string(options.frames) + ")");
  const bool validation = o.validation || env_flag("MORGANA_VALIDATION");

  Window window({scene.width, scene.height}, "morgana demo");
  ContextOptions context_options;
  context_options.validation = validation;
  context_options.instance_extensions = window.required_instance_extensions();
  context_options.swapchain = true;
  std::unique_ptr<Context> ctx = Context::create(context_options);
  std::cout << "morgana demo: scene " << scene.name << " on " << ctx->device_name() << " (" << ctx->driver_string()
            << ")" << (validation ? ", validation on" : "") << ", " << kFramesInFlight << " frames in flight\n"
            << key_help();
  try {
    Surface surface{*ctx, window.create_surface(ctx->instance())};
    Demo demo(*ctx, window, surface.handle, scene, options);
    demo.run();
    std::cout << demo.summary() << "\n";
  } catch (...) {
    if (validation) print_validation(*ctx);
    throw;
  }
  // Messages while the device and instance are destroyed (leaked objects) come after this count; the tests let
  // the layer log those to stdout as well and fail on them.
  if (!validation) return;
  print_validation(*ctx);
  const ValidationCounts counts = ctx->validation_counts();
  if (counts.errors || counts.warnings)
    throw Error("the validation layer reported " + std::to_string(counts.errors) + " errors and " +
                std::to_string(counts.warnings) + " warnings");
}

}  // namespace morgana::demo
