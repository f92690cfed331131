#include "report/frame.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "report/rendered.hpp"

namespace morgana::report {

namespace {
// Relative RMS luminance error of `frame` against `reference` box-filtered down to frame's size.
double relative_rms(const scene::OfflineFrame& frame, const scene::OfflineFrame& reference) {
  const uint32_t fx = reference.width / frame.width, fy = reference.height / frame.height;
  double error = 0, norm = 0;
  for (uint32_t y = 0; y < frame.height; ++y)
    for (uint32_t x = 0; x < frame.width; ++x) {
      double ref = 0;
      for (uint32_t j = 0; j < fy; ++j)
        for (uint32_t i = 0; i < fx; ++i) ref += luminance(reference.rgba, size_t(y * fy + j) * reference.width + x * fx + i);
      ref /= fx * fy;
      const double d = luminance(frame.rgba, size_t(y) * frame.width + x) - ref;
      error += d * d;
      norm += ref * ref;
    }
  return std::sqrt(error / std::max(norm, 1e-30));
}

}  // namespace

void frame(Context& ctx, const std::string& out_dir, Sweep sweep) {
  std::filesystem::create_directories(out_dir);
  const bool quick = sweep == Sweep::quick;
  const int frames = quick ? 2 : 5;
  scene::Scene s = scene::builtin_scene("default");
  {  // Frame resolution: each against the largest frame box-filtered to its size.
    const uint32_t width = quick ? 320 : 1280, height = quick ? 180 : 720;
    const std::vector<uint32_t> divisors = quick ? std::vector<uint32_t>{2, 1} : std::vector<uint32_t>{8, 4, 2, 1};
    s.width = width;
    s.height = height;
    const Rendered reference = render(ctx, s, frames);
    std::vector<std::string> settings;
    std::vector<double> errors, ms;
    for (uint32_t d : divisors) {
      s.width = width / d;
      s.height = height / d;
      const Rendered r = d == 1 ? reference : render(ctx, s, frames);
      settings.push_back(std::to_string(s.width) + "x" + std::to_string(s.height));
      errors.push_back(relative_rms(r.frame, reference.frame));
      ms.push_back(r.ms);
    }
    write_error_table(out_dir, "frame_resolution", "setting", settings, errors, ms, "Frame resolution (default scene)",
                      "relative RMS luminance error");
  }
  {  // Ocean grid cell size against the finest grid.
    // Cell sizes in pixels, the finest first (the reference).
    const std::vector<double> grids = quick ? std::vector{8.0, 16.0} : std::vector{2.0, 16.0, 8.0, 4.0};
    s.width = quick ? 160 : 640;
    s.height = quick ? 90 : 360;
    std::vector<std::string> settings;
    std::vector<double> errors, ms;
    Rendered reference;
    for (double g : grids) {
      s.ocean.grid_cell_px = g;
      const Rendered r = render(ctx, s, frames);
      if (g == grids[0]) reference = r;
      settings.push_back(std::to_string(int(g)) + "px");
      errors.push_back(relative_rms(r.frame, reference.frame));
      ms.push_back(r.ms);
    }
    const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
    write_error_table(out_dir, "ocean_grid_resolution", "setting", settings, errors, ms,
                      "Ocean grid cell size (default scene, " + size + ")", "relative RMS luminance error");
  }
}

}  // namespace morgana::report
