// `morgana bench tonemap --width W --height H [--frames N] [--operator NAME] [--srgb-target] [--hdr-scale S]`:
// GPU time of the tone-mapping passes (meter, expose, display) on a synthetic HDR frame of S times the target's
// size (a render scale; 1: the same size), median over N frames after a warm-up, then the same for every display
// transform ("transforms"). JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/packing.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bench.hpp"
#include "common/median.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/timing.hpp"
#include "morgana/testkit/offline.hpp"
#include "morgana/tonemap/tonemapper.hpp"

namespace {
using namespace morgana;

struct Options {
  uint32_t width = 1280, height = 720;
  int frames = 50;
  std::string op = "hue_preserving";
  bool srgb_target = false;
  double hdr_scale = 1.0;
};

constexpr int kWarmupFrames = 3;
const cli::ImageSize kFrameSize{16, 8192};

// A sky gradient over five decades with a bright disc: the content only matters for its (absent) branches.
std::vector<uint16_t> synthetic_hdr(uint32_t width, uint32_t height) {
  std::vector<uint16_t> halves(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const double sky = 0.02 * std::pow(10.0, 2.0 * y / double(height)) * (1.0 + 0.3 * std::sin(0.05 * x));
      const bool sun = std::hypot(x - 0.6 * width, y - 0.5 * height) < 0.01 * width;
      const float rgb[3] = {float(sun ? 2000 : 1.3 * sky), float(sun ? 1500 : 0.8 * sky), float(sun ? 900 : 0.5 * sky)};
      uint16_t* p = &halves[(size_t(y) * width + x) * 4];
      for (int c = 0; c < 3; ++c) p[c] = glm::packHalf1x16(rgb[c]);
      p[3] = glm::packHalf1x16(1.0f);
    }
  return halves;
}

// GPU times of the passes over frames of one Settings: name -> one value per timed frame, in first-seen order.
struct Timings {
  std::map<std::string, std::vector<double>> times;
  std::vector<std::string> order;
  std::vector<double> submit_to_complete_ms;  // host clock: recording, submission and wait included
};

Timings time_frames(Context& ctx, const Image& hdr, const Image& target, const tonemap::Settings& settings,
                    int frames) {
  Timings t;
  tonemap::Tonemapper tonemapper(ctx);
  Executor executor(ctx);
  GpuTimer timer(ctx);
  for (int frame = 0; frame < kWarmupFrames + frames; ++frame) {
    graph::Graph g;
    const graph::ImportState sampled{graph::kLayoutShaderReadOnly, graph::kStageNone, graph::kAccessNone};
    const graph::ImageHandle hdr_handle = g.import_image(
        "hdr", {hdr.ref.extent.width, hdr.ref.extent.height, uint32_t(hdr.ref.format)}, sampled, sampled);
    const graph::ImageHandle target_handle = g.import_image(
        "target", {target.ref.extent.width, target.ref.extent.height, uint32_t(target.ref.format)}, {}, {});
    tonemapper.add_passes(g, executor, hdr_handle, target_handle, settings, 1.0 / 30.0);
    const graph::Plan plan = g.compile();
    executor.bind(hdr_handle, hdr.ref);
    executor.bind(target_handle, target.ref);
    const auto submitted = std::chrono::steady_clock::now();
    testkit::run_graph(ctx, executor, g, plan, &timer);
    const std::chrono::duration<double, std::milli> waited = std::chrono::steady_clock::now() - submitted;
    if (frame < kWarmupFrames) continue;
    t.submit_to_complete_ms.push_back(waited.count());
    for (const PassTime& p : timer.results()) {
      if (!t.times.count(p.name)) t.order.push_back(p.name);
      t.times[p.name].push_back(p.ms);
    }
  }
  return t;
}

void run(const Options& o) {
  cli::require_image_options(o.width, o.height, o.frames, kFrameSize);
  require_range("--hdr-scale", o.hdr_scale, 0.25, 1.0);
  const uint32_t hdr_width = std::max(1u, uint32_t(std::lround(o.hdr_scale * o.width)));
  const uint32_t hdr_height = std::max(1u, uint32_t(std::lround(o.hdr_scale * o.height)));
  tonemap::Settings settings;
  settings.op = tonemap::operator_from_name(o.op);

  auto ctx = Context::create({});
  constexpr VkFormat kHdr = VK_FORMAT_R16G16B16A16_SFLOAT;
  const VkFormat target_format = o.srgb_target ? VK_FORMAT_B8G8R8A8_SRGB : VK_FORMAT_B8G8R8A8_UNORM;
  Image hdr =
      create_image(*ctx, {{hdr_width, hdr_height}, kHdr, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
  Image target = create_image(*ctx, {{o.width, o.height}, target_format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
  const std::vector<uint16_t> halves = synthetic_hdr(hdr_width, hdr_height);
  testkit::upload(*ctx, hdr.ref, {reinterpret_cast<const uint8_t*>(halves.data()), halves.size() * 2},
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

  const Timings chosen = time_frames(*ctx, hdr, target, settings, o.frames);
  // Every display transform on the same frame, so that their costs compare.
  nlohmann::json transforms = nlohmann::json::array();
  for (tonemap::Operator op : tonemap::kOperators) {
    tonemap::Settings each = settings;
    each.op = op;
    const Timings t = time_frames(*ctx, hdr, target, each, o.frames);
    transforms.push_back({{"operator", tonemap::operator_name(op)},
                          {"median_ms", cli::median(t.times.at("frame"))},
                          {"display_median_ms", cli::median(t.times.at("tonemap"))}});
  }
  // Sun glare (glare.hpp) at the eye's strength, a 60 degree field: its passes' sum beside the frame.
  tonemap::Settings glared = settings;
  glared.glare = 1.0;
  glared.pixel_angle_rad = 60.0 * M_PI / 180.0 / o.height;
  const Timings with_glare = time_frames(*ctx, hdr, target, glared, o.frames);
  double glare_ms = 0.0;
  for (const std::string& name : with_glare.order)
    if (name.rfind("glare.", 0) == 0) glare_ms += cli::median(with_glare.times.at(name));
  destroy(*ctx, target);
  destroy(*ctx, hdr);

  nlohmann::json j = cli::gpu_bench_json(*ctx, o.width, o.height);
  j.update({{"hdr_width", hdr_width}, {"hdr_height", hdr_height}, {"frames", o.frames}, {"operator", o.op},
      {"target_format", o.srgb_target ? "B8G8R8A8_SRGB" : "B8G8R8A8_UNORM"},
      {"median_ms", cli::median(chosen.times.at("frame"))}});
  // lavapipe's timestamps can miss compute work that a later pass waits for; this one cannot.
  j["submit_to_complete_median_ms"] = cli::median(chosen.submit_to_complete_ms);
  j["passes"] = nlohmann::json::array();
  for (const std::string& name : chosen.order)
    if (name != "frame") j["passes"].push_back({{"name", name}, {"median_ms", cli::median(chosen.times.at(name))}});
  j["transforms"] = transforms;
  j["glare"] = {{"median_ms", cli::median(with_glare.times.at("frame"))},
                {"glare_passes_ms", glare_ms},
                {"display_median_ms", cli::median(with_glare.times.at("tonemap"))}};
  cli::print_bench(j);
}

void declare(CLI::App& cmd, Options& o) {
  cli::add_image_options(cmd, o.width, o.height, o.frames, kFrameSize);
  cmd.add_option("--operator", o.op, "hue_preserving | pbr_neutral | uncharted2 | reinhard | reinhard_white | linear")
      ->capture_default_str();
  cmd.add_flag("--srgb-target", o.srgb_target, "B8G8R8A8_SRGB target (hardware encodes) instead of UNORM");
  cmd.add_option("--hdr-scale", o.hdr_scale, "HDR size / target size, a render scale [0.25, 1]")->capture_default_str();
}

}  // namespace

void morgana::cli::add_bench_tonemap_command(CLI::App& bench) {
  add_command<Options>(bench, "tonemap", "GPU time of the tone-mapping passes on a synthetic HDR frame", declare, run);
}
