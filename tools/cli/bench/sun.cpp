// `morgana bench sun --width W --height H [--frames N] [--profile P] [--fov-deg F] [--sky automatic|dome|per-pixel]`: GPU time of
// the sky pass and the sun pass (median over N frames after a warm-up) for a sun touching the horizon, looking at
// it 2 deg up, JSON on stdout. lavapipe's per-pass timestamps are not reliable (its rasteriser threads run behind
// the command stream); the sum, first to last timestamp, is.
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "common/median.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/sky_texture.hpp"
#include "morgana/testkit/sun_offline.hpp"
#include "morgana/sun/sky_dome.hpp"

namespace {
using morgana::cli::median;

using namespace morgana;

struct Options {
  uint32_t width = 1280, height = 720;
  int frames = 30;
  std::string profile = "thesis-inferior";
  double elevation_deg = -0.2;
  double fov_deg = 50.0;
  std::string sky = "automatic";
};

const cli::ImageSize kFrameSize{16, 8192};

void run(const Options& o) {
  cli::require_image_options(o.width, o.height, o.frames, kFrameSize);
  require_range("--fov-deg", o.fov_deg, 0.1, 120.0);
  auto ctx = Context::create({});
  const atmosphere::Profile profile = atmosphere::load_profile(o.profile);
  atmosphere::TableSettings settings;
  settings.observer_height_m = profile.default_observer_height_m;
  const atmosphere::RefractionTable table = atmosphere::build_refraction_table(profile, settings);
  std::map<std::string, std::vector<double>> times;
  std::size_t dome_cells = 0;
  {
    sun::SunPass pass(*ctx);
    pass.set_table(table);
    sun::OfflineRenderer renderer(*ctx, o.width, o.height);
    const double elevation = glm::radians(o.elevation_deg);
    renderer.set_sky(sky::cook(3.0, 0.1, std::max(0.0, pass.sky_sun_elevation(elevation))));
    Camera camera;
    camera.position = {0.0, 0.0, settings.observer_height_m};
    camera.yaw = glm::radians(270.0);
    camera.pitch = glm::radians(2.0);
    camera.fov_y = glm::radians(o.fov_deg);
    camera.aspect = double(o.width) / o.height;
    camera.height_px = o.height;
    GpuTimer timer(*ctx);
    sun::SunFrame frame{camera.gpu(), elevation, glm::radians(270.0), 3.0};
    dome_cells = sun::visible_dome_grid(frame.camera, frame.sun_azimuth, elevation,
                                        table.sea_horizon[table.green_band()],
                                        int(sky::kSkyTextureWidth), int(sky::kSkyTextureHeight)).cells();
    frame.sky_shading = o.sky == "dome" ? sun::SkyShading::dome
                      : o.sky == "per-pixel" ? sun::SkyShading::per_pixel : sun::SkyShading::automatic;
    for (int f = 0; f < 3 + o.frames; ++f) {
      renderer.render(pass, frame, &timer, false);
      if (f < 3) continue;
      for (const PassTime& t : timer.results()) times[t.name].push_back(t.ms);
    }
  }
  nlohmann::json j = cli::gpu_bench_json(*ctx, o.width, o.height);
  j.update({{"frames", o.frames}, {"profile", o.profile}, {"sun_elevation_deg", o.elevation_deg},
      {"fov_deg", o.fov_deg}, {"sky", o.sky}, {"dome_cells", dome_cells}});
  // One pass since the disc joined the sky's rendering: its time is the pair's (kept under both keys).
  const std::vector<double>& pass = times.count("sun.sky+disc") ? times["sun.sky+disc"] : times["sun.sky"];
  j["sky_pass_median_ms"] = median(pass);
  j["sun_pass_median_ms"] = median(pass);
  j["sky_plus_sun_median_ms"] = median(times["frame"]);
  cli::print_bench(j);
}

void declare(CLI::App& cmd, Options& o) {
  cli::add_image_options(cmd, o.width, o.height, o.frames, kFrameSize);
  cmd.add_option("--profile", o.profile, "built-in profile or profile JSON file")->capture_default_str();
  cmd.add_option("--elevation-deg", o.elevation_deg, "true sun elevation")->capture_default_str();
  cmd.add_option("--fov-deg", o.fov_deg, "vertical field of view [0.1, 120]")->capture_default_str();
  cmd.add_option("--sky", o.sky, "how the sky pass reads the sky texture: automatic, dome, per-pixel")
      ->check(CLI::IsMember({"automatic", "dome", "per-pixel"}))
      ->capture_default_str();
}

}  // namespace

void morgana::cli::add_bench_sun_command(CLI::App& bench) {
  add_command<Options>(bench, "sun", "GPU time of the sky pass and the sun pass", declare, run);
}
