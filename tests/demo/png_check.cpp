// Checks a demo screenshot: the PNG exists, has the expected size and shows a picture (not one flat colour).
// --compare-scene NAME: it must also match the renderer's offline frame of that scene (docs/design.md §14
// tolerance: at most 0.1% of channels off by more than 5/255), which proves the swapchain path presents what the
// renderer drew (channel order, encoding, orientation); with --exr FILE, the demo's EXR capture of the same frame
// must match the offline linear radiance (at most 0.1% of channels off by more than 2% + 1e-4).
// --brighter-than OTHER.png FACTOR: the mean colour (all three channels' mean of the 8-bit values) must be at least
// FACTOR times OTHER's (a panel change that must brighten the picture did).
// --differs-from OTHER.png FRACTION: at least FRACTION of the pixels differ from OTHER's by more than 5/255 in some
// channel (the window screenshot shows the panel over the frame); --matches OTHER.png: none does (a hidden panel).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "image_io.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace {
constexpr int kMinRange = 16;           // levels between darkest and brightest value of some channel
constexpr int kTolerance = 5;           // per channel, of 255
constexpr double kMaxOverFraction = 1e-3;
constexpr double kHdrRelative = 2e-2, kHdrAbsolute = 1e-4;  // EXR: half floats; the demo's table is of the quantised eye height

int fail(const std::string& why) {
  std::fprintf(stderr, "png_check: FAIL: %s\n", why.c_str());
  return 1;
}

template <typename Png, typename Diff>
size_t count_over(const Png& values, const std::vector<float>& offline, Diff over) {
  size_t n = 0;
  for (size_t i = 0; i < offline.size(); ++i)
    if (i % 4 != 3) n += over(values[i], offline[i]);  // the demo writes an opaque alpha
  return n;
}

morgana::scene::OfflineFrame offline_frame(morgana::Context& ctx, const std::string& scene_name, uint32_t width,
                                           uint32_t height, bool hdr) {
  morgana::scene::Scene scene = morgana::scene::load_scene(scene_name);
  scene.width = width;
  scene.height = height;
  morgana::scene::Renderer renderer(ctx);
  renderer.set_scene(scene);
  return morgana::scene::render_offline(ctx, renderer, hdr);
}

int compare_with_offline(const morgana::io::Image8& png, const std::string& scene_name, const std::string& exr_path) {
  auto ctx = morgana::Context::create({.validation = true});
  const morgana::scene::OfflineFrame frame = offline_frame(*ctx, scene_name, png.width, png.height, false);
  int max_diff = 0;
  const size_t over = count_over(png.rgba, frame.rgba, [&](uint8_t v, float expected) {
    const int diff = std::abs(int(v) - int(std::lround(expected * 255.0f)));
    max_diff = std::max(max_diff, diff);
    return diff > kTolerance;
  });
  const size_t channels = png.rgba.size() / 4 * 3;
  std::printf("png_check: against the offline render of %s: max difference %d/255, %zu of %zu channels over %d\n",
              scene_name.c_str(), max_diff, over, channels, kTolerance);
  if (double(over) > kMaxOverFraction * double(channels)) return fail("the screenshot differs from the offline render");
  if (!exr_path.empty()) {
    const morgana::io::ImageF exr = morgana::io::read_exr(exr_path);
    if (exr.width != png.width || exr.height != png.height) return fail(exr_path + " has another size than the PNG");
    const morgana::scene::OfflineFrame hdr = offline_frame(*ctx, scene_name, png.width, png.height, true);
    double max_relative = 0, peak = 0;
    const size_t hdr_over = count_over(exr.rgba, hdr.rgba, [&](float v, float expected) {
      const double diff = std::abs(double(v) - double(expected));
      max_relative = std::max(max_relative, diff / std::max(double(std::abs(expected)), kHdrAbsolute));
      peak = std::max(peak, double(expected));
      return !(diff <= kHdrRelative * std::abs(expected) + kHdrAbsolute);  // NaN fails
    });
    std::printf("png_check: %s against the offline radiance (peak %.4g): max relative difference %.3g, %zu of %zu "
                "channels over %g + %g\n",
                exr_path.c_str(), peak, max_relative, hdr_over, channels, kHdrRelative, kHdrAbsolute);
    if (double(hdr_over) > kMaxOverFraction * double(channels)) return fail("the EXR differs from the offline radiance");
  }
  if (ctx->validation_counts().errors || ctx->validation_counts().warnings) return fail("validation messages in the offline render");
  return 0;
}

std::array<double, 3> mean_colour(const morgana::io::Image8& png) {
  std::array<double, 3> sum{};
  for (size_t i = 0; i < png.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) sum[c] += png.rgba[i + c];
  for (double& s : sum) s /= double(png.rgba.size() / 4);
  return sum;
}

double fraction_differing(const morgana::io::Image8& png, const std::string& other_path) {
  const morgana::io::Image8 other = morgana::io::read_png(other_path);
  if (other.width != png.width || other.height != png.height) throw std::runtime_error(other_path + " has another size");
  size_t differing = 0;
  for (size_t i = 0; i < png.rgba.size(); i += 4) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs |= std::abs(int(png.rgba[i + c]) - int(other.rgba[i + c])) > kTolerance;
    differing += differs;
  }
  const double fraction = double(differing) / double(png.rgba.size() / 4);
  std::printf("png_check: %.4f of the pixels differ from %s by more than %d/255\n", fraction, other_path.c_str(), kTolerance);
  return fraction;
}

int compare_brightness(const morgana::io::Image8& png, const std::string& other_path, double factor) {
  const morgana::io::Image8 other = morgana::io::read_png(other_path);
  const std::array<double, 3> a = mean_colour(png), b = mean_colour(other);
  const double mean_a = (a[0] + a[1] + a[2]) / 3, mean_b = (b[0] + b[1] + b[2]) / 3;
  std::printf("png_check: mean colour %.1f %.1f %.1f (%.2f) against %s: %.1f %.1f %.1f (%.2f), ratio %.3f (at least %.3f)\n",
              a[0], a[1], a[2], mean_a, other_path.c_str(), b[0], b[1], b[2], mean_b, mean_a / mean_b, factor);
  if (!(mean_a >= factor * mean_b)) return fail("the picture is not brighter than " + other_path + " by the factor");
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: %s FILE.png WIDTH HEIGHT [--compare-scene NAME [--exr FILE.exr]] [--brighter-than OTHER.png FACTOR]\n"
                 "       [--differs-from OTHER.png FRACTION] [--matches OTHER.png]\n",
                 argv[0]);
    return 2;
  }
  std::string scene_name, exr_path, brighter_than, differs_from, matches;
  double factor = 0, min_fraction = 0;
  for (int i = 4; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--compare-scene" && i + 1 < argc) {
      scene_name = argv[++i];
    } else if (arg == "--exr" && i + 1 < argc) {
      exr_path = argv[++i];
    } else if (arg == "--differs-from" && i + 2 < argc) {
      differs_from = argv[++i];
      min_fraction = std::atof(argv[++i]);
    } else if (arg == "--matches" && i + 1 < argc) {
      matches = argv[++i];
    } else if (arg == "--brighter-than" && i + 2 < argc) {
      brighter_than = argv[++i];
      factor = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "png_check: unknown or incomplete option %s\n", arg.c_str());
      return 2;
    }
  }
  try {
    const morgana::io::Image8 png = morgana::io::read_png(argv[1]);
    const uint32_t width = uint32_t(std::stoul(argv[2])), height = uint32_t(std::stoul(argv[3]));
    if (png.width != width || png.height != height)
      return fail(std::string(argv[1]) + " is " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                  ", expected " + std::to_string(width) + "x" + std::to_string(height));
    int range = 0;
    for (int c = 0; c < 3; ++c) {
      uint8_t lo = 255, hi = 0;
      for (size_t i = c; i < png.rgba.size(); i += 4) {
        lo = std::min(lo, png.rgba[i]);
        hi = std::max(hi, png.rgba[i]);
      }
      range = std::max(range, hi - lo);
    }
    std::printf("png_check: %s %ux%u, largest channel range %d/255\n", argv[1], png.width, png.height, range);
    if (range < kMinRange) return fail("the screenshot is (nearly) uniform");
    if (!scene_name.empty())
      if (int r = compare_with_offline(png, scene_name, exr_path)) return r;
    if (!differs_from.empty() && !(fraction_differing(png, differs_from) >= min_fraction))
      return fail("fewer pixels than " + std::to_string(min_fraction) + " differ from " + differs_from);
    if (!matches.empty() && fraction_differing(png, matches) > 0) return fail("pixels differ from " + matches);
    if (!brighter_than.empty()) return compare_brightness(png, brighter_than, factor);
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
