#include "report/quality.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "morgana/engine/error.hpp"
#include "morgana/scene/quality.hpp"
#include "morgana/scene/renderer.hpp"
#include "report/rendered.hpp"

namespace morgana::report {

namespace {
const char* const kPresets[] = {"low", "high", "reference"};

// Mean over pixels of |L - L_ref| / (L_ref + 1% of the reference's mean): relative, but a black pixel of the
// reference does not make one pixel's error infinite.
double mean_relative_error(const scene::OfflineFrame& frame, const scene::OfflineFrame& reference) {
  const size_t pixels = size_t(frame.width) * frame.height;
  double mean = 0.0;
  for (size_t i = 0; i < pixels; ++i) mean += luminance(reference.rgba, i) / double(pixels);
  double error = 0.0;
  for (size_t i = 0; i < pixels; ++i) {
    const double ref = luminance(reference.rgba, i);
    error += std::abs(luminance(frame.rgba, i) - ref) / (ref + 0.01 * mean + 1e-30);
  }
  return error / double(pixels);
}

// Bands of apparent altitude below the sea horizon (deg): where glitter and foam shimmer first.
struct Band {
  double top_deg, bottom_deg;
};
const Band kBands[] = {{0.0, 0.25}, {0.25, 1.0}, {1.0, 3.0}};

// Per band: the mean over consecutive frames of the mean |L_t - L_t-1| over the band's sea pixels, over the band's
// mean luminance.
std::vector<double> flicker(Context& ctx, scene::Scene s, int frames) {
  scene::Renderer renderer(ctx);
  const morgana::Camera camera = scene::scene_camera(s);
  std::vector<double> change(std::size(kBands), 0.0), level(std::size(kBands), 0.0);
  const double start = s.time_s;
  scene::OfflineFrame last;
  for (int f = 0; f < frames; ++f) {
    s.time_s = start + f / 30.0;
    renderer.set_scene(s);
    const scene::OfflineFrame frame = scene::render_offline(ctx, renderer, true);
    if (f > 0) {
      for (uint32_t y = 0; y < frame.height; ++y)
        for (uint32_t x = 0; x < frame.width; ++x) {
          const size_t i = size_t(y) * frame.width + x;
          const double below = frame.report.sea_horizon_rad -
                               std::asin(camera.ray({(x + 0.5) / frame.width, (y + 0.5) / frame.height}).z);
          for (size_t b = 0; b < std::size(kBands); ++b)
            if (frame.rgba[4 * i + 3] == 0.0f && below > kBands[b].top_deg * M_PI / 180.0 &&
                below <= kBands[b].bottom_deg * M_PI / 180.0) {
              change[b] += std::abs(luminance(frame.rgba, i) - luminance(last.rgba, i));
              level[b] += luminance(frame.rgba, i);
            }
        }
    }
    last = frame;
  }
  std::vector<double> out(std::size(kBands));
  for (size_t b = 0; b < out.size(); ++b) out[b] = level[b] > 0.0 ? change[b] / level[b] : 0.0;
  return out;
}
}  // namespace

// The reference a preset is measured against: `reference` on the preset's own wave field (its FFT size and
// cascades), so the error is that of its shading, grid and sky lookup and not the difference between two random
// seas (a 512² sea is another realisation).
scene::Scene reference_on_the_waves_of(scene::Scene s, const char* preset) {
  s.quality = preset;
  const scene::Scene drawn = scene::with_quality(s, scene::scene_quality(s, scene::Quality::low));
  s.quality = "reference";
  s.ocean.fft_size = drawn.ocean.fft_size;
  s.ocean.cascades = drawn.ocean.cascades;
  return s;
}

void quality(Context& ctx, const std::string& out_dir, Sweep sweep) {
  std::filesystem::create_directories(out_dir);
  const bool quick = sweep == Sweep::quick;
  const uint32_t width = quick ? 64 : 320, height = quick ? 36 : 180;
  const int frames = quick ? 1 : 3, flicker_frames = quick ? 4 : 16;
  const std::vector<std::string> names =
      quick ? std::vector<std::string>{"default", "storm"} : scene::builtin_names();

  std::vector<double> errors(std::size(kPresets), 0.0), ms(std::size(kPresets), 0.0);
  const std::string scenes_csv = out_dir + "/quality_scenes.csv";
  std::ofstream per_scene(scenes_csv);
  if (!per_scene) throw InputError("--out: cannot write " + scenes_csv);
  per_scene << "scene,preset,error,ms\n";
  for (const std::string& name : names) {
    scene::Scene s = scene::builtin_scene(name);
    s.width = width;
    s.height = height;
    for (size_t p = 0; p < std::size(kPresets); ++p) {
      s.quality = kPresets[p];
      const Rendered rendered = render(ctx, s, frames);
      const bool reference = p + 1 == std::size(kPresets);
      const double error =
          reference ? 0.0
                    : mean_relative_error(rendered.frame, render(ctx, reference_on_the_waves_of(s, kPresets[p]), 1).frame);
      per_scene << name << "," << kPresets[p] << "," << error << "," << rendered.ms << "\n";
      errors[p] += error / double(names.size());
      ms[p] += rendered.ms / double(names.size());
    }
  }
  per_scene.close();
  write_error_table(out_dir, "quality", "preset", {kPresets, kPresets + std::size(kPresets)}, errors, ms,
                    "Quality presets against reference (" + std::to_string(names.size()) + " scenes, " +
                        std::to_string(width) + "x" + std::to_string(height) + ")",
                    "mean relative luminance error");

  const std::string flicker_csv = out_dir + "/quality_flicker.csv";
  std::ofstream out(flicker_csv);
  if (!out) throw InputError("--out: cannot write " + flicker_csv);
  out << "preset,band,flicker,flicker_over_reference\n";
  scene::Scene s = scene::builtin_scene("default");
  s.width = width;
  s.height = height;
  for (size_t p = 0; p + 1 < std::size(kPresets); ++p) {
    s.quality = kPresets[p];
    const std::vector<double> preset = flicker(ctx, s, flicker_frames);
    const std::vector<double> reference = flicker(ctx, reference_on_the_waves_of(s, kPresets[p]), flicker_frames);
    for (size_t b = 0; b < std::size(kBands); ++b)
      out << kPresets[p] << "," << kBands[b].top_deg << "-" << kBands[b].bottom_deg << " deg," << preset[b] << ","
          << (reference[b] > 0.0 ? preset[b] / reference[b] : 0.0) << "\n";
  }
  std::cout << "wrote " << scenes_csv << " and " << flicker_csv << "\n";
}

}  // namespace morgana::report
