// `morgana bench ocean`: GPU time of the sea at a screen size (median over frames, GpuTimer): the surface pass
// (projected grid + shading), its uniform upload, and the waves' passes (spectrum, FFT, field image) that feed it.
// A sunset over a moderate sea seen from 10 m, the glitter path in view (the expensive case).
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "common/median.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/testkit/surface_preview.hpp"

namespace {
using morgana::cli::median;

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct Options {
  uint32_t width = 1280, height = 720;
  uint32_t frames = 30;
  uint32_t size = 128, cascades = 2;
  double grid_cell_px = 8;
};

const morgana::cli::ImageSize kFrameSize{16, 8192, "target"};

void run(const Options& o) {
  morgana::cli::require_image_options(o.width, o.height, o.frames, kFrameSize);
  auto ctx = morgana::Context::create({});
  morgana::ocean::SurfacePreview preview(*ctx);
  morgana::GpuTimer timer(*ctx);
  morgana::ocean::SurfacePreviewSettings s;
  s.width = o.width;
  s.height = o.height;
  s.waves.spectrum.wind_speed_mps = 9;
  s.waves.spectrum.wind_direction_rad = 0.6;
  s.waves.size = o.size;
  s.waves.cascade_count = o.cascades;
  s.waves.largest_patch_m = 600;
  s.sun_elevation_deg = 3;
  s.sun_azimuth_deg = 250;
  s.camera.position = {0, 0, 10};
  s.camera.yaw = 250 * kDegree;
  s.camera.pitch = -6 * kDegree;
  s.camera.fov_y = 50 * kDegree;
  s.surface.grid_cell_px = o.grid_cell_px;
  std::map<std::string, std::vector<double>> times;
  uint32_t triangles = 0;
  for (uint32_t frame = 0; frame < o.frames + 2; ++frame) {
    s.time_s = 0.04 * frame;
    const morgana::ocean::SurfacePreviewImage image = preview.render(s, &timer);
    triangles = image.triangles;
    if (frame < 2) continue;  // warm-up
    for (const morgana::PassTime& t : image.times) times[t.name].push_back(t.ms);
  }
  nlohmann::json out = morgana::cli::gpu_bench_json(*ctx, o.width, o.height);
  out.update({{"fft_size", o.size}, {"cascades", o.cascades}, {"grid_cell_px", o.grid_cell_px}, {"triangles", triangles}
      });
  double waves = 0;
  for (const char* pass : {"ocean spectrum", "ocean field image"}) waves += median(times[pass]);
  for (const auto& [name, values] : times)
    if (name.rfind("ocean fft", 0) == 0) waves += median(values);
  out["surface_ms"] = median(times["ocean surface"]);
  out["surface_uniforms_ms"] = median(times["ocean surface uniforms"]);
  out["waves_ms"] = waves;
  nlohmann::json passes;
  for (const auto& [name, values] : times) passes[name] = median(values);
  out["passes_median_ms"] = passes;
  morgana::cli::print_bench(out);
}

void declare(CLI::App& cmd, Options& o) {
  morgana::cli::add_image_options(cmd, o.width, o.height, o.frames, kFrameSize);
  cmd.add_option("--fft-size", o.size, "FFT size per cascade, 64..512")->capture_default_str();
  cmd.add_option("--cascades", o.cascades, "Cascade count, 1..4")->capture_default_str();
  cmd.add_option("--grid-cell", o.grid_cell_px, "Projected-grid cell size in pixels (quality), 2..64")
      ->capture_default_str();
}

}  // namespace

void morgana::cli::add_bench_ocean_command(CLI::App& bench) {
  add_command<Options>(bench, "ocean",
                       "Median GPU time of the sea surface pass and of the waves passes (sunset, 9 m/s, camera 10 m)",
                       declare, run);
}
