// `morgana bench sky`: GPU time of the sky texture pass (median over frames, GpuTimer) and CPU time of the cook
// step that feeds it every frame, of the ocean's sky irradiance (`irradiance_us`) and of the frame's lighting for
// host objects (`frame_lighting_us`, with the sun pass's box; `frame_lighting_own_box_us`, finding it).
#include <chrono>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "common/median.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/scene/frame_lighting.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/sun/sun_extent.hpp"
#include "morgana/testkit/sky_texture_reader.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Options {
  uint32_t width = morgana::sky::kSkyTextureWidth, height = morgana::sky::kSkyTextureHeight;
  uint32_t frames = 100;
};

// Median wall time of cook() in ms, over a sunset's worth of sun elevations (one per frame of a renderer).
double median_cook_ms(uint32_t calls) {
  std::vector<double> times;
  double sink = 0;  // keeps the calls from being optimised away
  for (uint32_t i = 0; i < calls; ++i) {
    const double elevation = (10.0 - 18.0 * i / calls) * kPi / 180.0;
    const auto start = std::chrono::steady_clock::now();
    sink += morgana::sky::cook(3.0, 0.1, elevation).rgb[0].radiance_scale;
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  if (!(sink > 0)) throw morgana::Error("bench sky: cook returned no radiance");
  return morgana::cli::median(times);
}

// Median wall time of the ocean's per-frame sky irradiance in us, over the same sunset (the sun moves every frame:
// nothing to cache).
double median_irradiance_us(uint32_t calls) {
  std::vector<double> times;
  double sink = 0;
  for (uint32_t i = 0; i < calls; ++i) {
    const auto sky = morgana::sky::cook(3.0, 0.1, (10.0 - 18.0 * i / calls) * kPi / 180.0);
    const auto start = std::chrono::steady_clock::now();
    sink += morgana::ocean::sky_irradiance(sky).g;
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  if (!(sink > 0)) throw morgana::Error("bench sky: no sky irradiance");
  return morgana::cli::median(times);
}

// Median wall time of the frame's lighting for host objects (scene::frame_lighting) in us: the default scene's
// sunset, the sun moving every frame, the refraction table built once beforehand; with the sun's apparent box
// given (a frame has it from the sun pass) and without.
struct FrameLightingTimes {
  double with_box_us, without_box_us;
};
FrameLightingTimes median_frame_lighting_us(uint32_t calls) {
  morgana::scene::Scene scene = morgana::scene::load_scene("default");
  morgana::atmosphere::TableSettings settings;
  settings.observer_height_m = scene.camera.height_m;
  const morgana::atmosphere::RefractionTable table =
      morgana::atmosphere::build_refraction_table(morgana::atmosphere::load_profile(scene.atmosphere.profile), settings);
  const auto bands = morgana::sun::sun_bands(table.bands_nm, scene.sky.turbidity);
  std::vector<double> with_box, without_box;
  double sink = 0;
  for (uint32_t i = 0; i < calls; ++i) {
    scene.sun.elevation_deg = 5.0 - 6.0 * i / calls;
    const morgana::sun::ApparentBox box = morgana::sun::apparent_box(
        table, bands, scene.sun.elevation_deg * kPi / 180.0, scene.sun.azimuth_deg * kPi / 180.0,
        morgana::sky::kSolarRadius, 2e-4);
    for (const bool given : {true, false}) {
      const auto start = std::chrono::steady_clock::now();
      sink += morgana::scene::frame_lighting(scene, table, given ? &box : nullptr).sky.up_irradiance.g;
      (given ? with_box : without_box)
          .push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    }
  }
  if (!(sink > 0)) throw morgana::Error("bench sky: no frame lighting");
  return {morgana::cli::median(with_box), morgana::cli::median(without_box)};
}

const morgana::cli::ImageSize kTextureSize{2, 4096, "sky texture", 1, 100000};

void run(const Options& o) {
  morgana::cli::require_image_options(o.width, o.height, o.frames, kTextureSize);
  auto ctx = morgana::Context::create({});
  morgana::sky::SkyTexturePass pass(*ctx);
  morgana::sky::SkyTextureReader reader(*ctx, pass);
  const morgana::sky::CookedSky sky = morgana::sky::cook(3.0, 0.1, 10.0 * kPi / 180.0);
  nlohmann::json out = morgana::cli::gpu_bench_json(*ctx, o.width, o.height);
  out.update({{"median_ms", reader.median_pass_ms(sky, o.width, o.height, o.frames)}, {"cook_ms", median_cook_ms(1000)},
      {"irradiance_us", median_irradiance_us(200)}});
  const FrameLightingTimes lighting = median_frame_lighting_us(50);
  out["frame_lighting_us"] = lighting.with_box_us;
  out["frame_lighting_own_box_us"] = lighting.without_box_us;
  morgana::cli::print_bench(out);
}

void declare(CLI::App& cmd, Options& o) {
  morgana::cli::add_image_options(cmd, o.width, o.height, o.frames, kTextureSize);
}

}  // namespace

void morgana::cli::add_bench_sky_command(CLI::App& bench) {
  add_command<Options>(bench, "sky",
                       "Median GPU time of the sky texture pass (turbidity 3, albedo 0.1, sun at 10 deg), of the CPU "
                       "cook step and of the ocean's sky irradiance",
                       declare, run);
}
