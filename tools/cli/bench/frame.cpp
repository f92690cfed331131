// `morgana bench frame`: whole-frame GPU time (submit to completion) and per-pass GPU times for a scene, against
// the reference pass (one full-screen texture copy at the frame's size) timed the same way, interleaved.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <ctime>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "common/median.hpp"
#include "common/quality_option.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_check.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/scene/quality.hpp"
#include "morgana/testkit/offline.hpp"
#include "morgana/testkit/reference_pass.hpp"

namespace {
using morgana::cli::median;
struct Options {
  std::string scene = "default";
  uint32_t width = 1280, height = 720, frames = 30;
  double bob_m = 0.0;  // camera bobbing amplitude (a ship's deck): a new eye height every frame
  std::optional<std::string> quality;
};

// CPU time of the calling thread (ms): what record() costs the host's render thread, without the time the OS gave
// its core to another process.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, size_t(p * values.size()))];
}

const morgana::cli::ImageSize kFrameSize{16, 8192, "frame", 3, 10000};

void run(const Options& o) {
  morgana::cli::require_image_options(o.width, o.height, o.frames, kFrameSize);
  morgana::require_range("--bob-m", o.bob_m, 0.0, 100.0);
  morgana::scene::Scene scene = morgana::scene::load_scene(o.scene);
  scene.width = o.width;
  scene.height = o.height;
  morgana::cli::apply_quality_option(scene, o.quality, "auto");
  auto ctx = morgana::Context::create({});
  // A real-time host: refraction tables for new eye heights are built on the worker thread.
  morgana::scene::RendererOptions options;
  options.table_builds = morgana::scene::TableBuilds::asynchronous;
  morgana::scene::Renderer renderer(*ctx, options);
  // The host's target: an sRGB swapchain-like image, so the hardware encodes.
  morgana::Image target = morgana::create_image(*ctx, {{o.width, o.height}, VK_FORMAT_R8G8B8A8_SRGB,
                                                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
  morgana::scene::FrameTarget frame_target;
  frame_target.image = target.ref;
  const morgana::testkit::ReferencePass reference(*ctx, {o.width, o.height}, VK_FORMAT_R8G8B8A8_SRGB);
  const auto wall_ms = [&](const std::function<void(VkCommandBuffer)>& record) {
    const auto begin = std::chrono::steady_clock::now();
    morgana::testkit::submit_and_wait(*ctx, record);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  };
  std::vector<double> frame_ms, record_ms, record_wall_ms, reference_ms;
  std::map<std::string, std::vector<double>> pass_ms;
  std::vector<std::string> order;
  const double start = scene.time_s, eye_height = scene.camera.height_m;
  for (uint32_t i = 0; i < o.frames + 2; ++i) {  // two warm-up frames build tables and pipelines
    scene.time_s = start + i / 30.0;
    scene.camera.height_m = eye_height + o.bob_m * std::sin(2.0 * M_PI * scene.time_s / 4.0);  // a 4 s swell
    renderer.set_scene(scene);
    double record = 0.0, record_wall = 0.0;
    const double ms = wall_ms([&](VkCommandBuffer cmd) {
      const auto record_begin = std::chrono::steady_clock::now();
      const double cpu_begin = thread_cpu_ms();
      renderer.record(cmd, frame_target, true);
      record = thread_cpu_ms() - cpu_begin;
      record_wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - record_begin).count();
    });
    const auto& report = renderer.report(true);
    const double reference_pass = wall_ms([&](VkCommandBuffer cmd) { reference.record(cmd, target.ref); });
    if (i < 2) continue;
    frame_ms.push_back(ms);
    record_ms.push_back(record);
    record_wall_ms.push_back(record_wall);
    reference_ms.push_back(reference_pass);
    for (const auto& t : report.timings) {
      if (!pass_ms.count(t.name)) order.push_back(t.name);
      pass_ms[t.name].push_back(t.ms);
    }
  }
  morgana::destroy(*ctx, target);
  nlohmann::json out = morgana::cli::gpu_bench_json(*ctx, o.width, o.height);
  out.update({{"scene", scene.name}, {"quality", renderer.drawn_scene().quality.value()}, {"frames", o.frames},
      {"median_ms", median(frame_ms)}, {"p90_ms", percentile(frame_ms, 0.9)},
      {"reference_pass_ms", median(reference_ms)}, {"frame_over_reference", median(frame_ms) / median(reference_ms)},
      {"bob_m", o.bob_m}});
  // Renderer::record alone: the render thread's CPU time, and the wall time (which adds waits and the OS's
  // preemptions of this thread).
  out["record_cpu_median_ms"] = median(record_ms);
  out["record_cpu_p99_ms"] = percentile(record_ms, 0.99);
  out["record_wall_median_ms"] = median(record_wall_ms);
  out["record_wall_p99_ms"] = percentile(record_wall_ms, 0.99);
  out["passes"] = nlohmann::json::array();
  for (const auto& name : order) out["passes"].push_back({{"name", name}, {"median_ms", median(pass_ms[name])}});
  morgana::cli::print_bench(out);
}

void declare(CLI::App& cmd, Options& o) {
  cmd.add_option("--scene", o.scene, "built-in scene name or scene JSON file")->capture_default_str();
  morgana::cli::add_image_options(cmd, o.width, o.height, o.frames, kFrameSize);
  cmd.add_option("--bob-m", o.bob_m, "camera bobbing amplitude (m), a 4 s period [0, 100]")->capture_default_str();
  morgana::cli::add_quality_option(&cmd, o.quality, "auto");
}

}  // namespace

void morgana::cli::add_bench_frame_command(CLI::App& bench) {
  add_command<Options>(bench, "frame", "Whole-frame time (submit to completion) and per-pass GPU times", declare, run);
}
