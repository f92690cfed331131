// `morgana ocean height`: the sea's surface above one world point of a scene at a time, from the CPU query
// (ocean::SurfaceQuery), and with --compare-gpu the same point reconstructed from the scene's GPU field read back.
#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "morgana/engine/context.hpp"
#include "morgana/ocean/surface_query.hpp"
#include "common/quality_option.hpp"
#include "morgana/testkit/gpu_wave_field.hpp"
#include "ocean/ocean.hpp"

namespace {
using namespace morgana;

struct HeightOptions {
  std::string scene = "default";
  double x = 0, y = 0, t = 0;
  bool compare_gpu = false;
  std::optional<std::string> quality;
};

nlohmann::json vector_json(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

void run_height(const HeightOptions& o) {
  const ocean::OceanWavesSettings settings = cli::rendered_waves(o.scene, o.quality);
  const ocean::SurfaceQuery query(settings);
  const glm::dvec2 xy(o.x, o.y);
  const auto start = std::chrono::steady_clock::now();
  const ocean::SurfaceSample s = query.query(xy, o.t);
  const double query_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json out = {{"scene", o.scene}, {"x_m", o.x}, {"y_m", o.y}, {"t_s", o.t}, {"height_m", s.height_m},
      {"normal", vector_json(s.normal)}, {"velocity", vector_json(s.velocity)},
      {"grid_point_m", {s.grid_point_m.x, s.grid_point_m.y}}, {"residual_m", s.residual_m},
      {"iterations", s.iterations}, {"method", query.choose(1) == ocean::TexelMethod::fft ? "fft" : "direct_sum"}};
  out["query_us"] = query_us;  // one point, the spectra at t included
  if (o.compare_gpu) {
    auto ctx = Context::create({});
    ocean::OceanWaves waves(*ctx);
    waves.set(settings);
    const ocean::GpuWaveFields gpu = ocean::compute_gpu_wave_fields(*ctx, waves, o.t);
    const ocean::SurfaceSample g =
        ocean::surface_above(ocean::field_texels(gpu.cascades), query.patch_m(), settings.size, xy);
    out["gpu_height_m"] = g.height_m;
    out["gpu_normal"] = vector_json(g.normal);
    out["abs_diff_m"] = std::abs(g.height_m - s.height_m);
    out["gpu_device"] = ctx->device_name();
  }
  std::cout << out.dump(2) << "\n";
}
}  // namespace

void morgana::cli::add_ocean_height_command(CLI::App& ocean) {
  CLI::App* height =
      ocean.add_subcommand("height", "The sea's surface above (x, y) at time t (JSON): height, normal, velocity");
  auto options = std::make_shared<HeightOptions>();
  height->add_option("--scene", options->scene, "built-in scene name or JSON file")->capture_default_str();
  cli::add_quality_option(height, options->quality, "high, as `morgana render`");
  height->add_option("--x", options->x, "world x (east), m")->required();
  height->add_option("--y", options->y, "world y (north), m")->required();
  height->add_option("--t", options->t, "simulated time, s [0, 4.29e9)")->required();
  height->add_flag("--compare-gpu", options->compare_gpu,
                   "also reconstruct the point from the scene's GPU field (lavapipe) read back");
  height->callback([options] { run_height(*options); });
}
