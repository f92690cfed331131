// `morgana sun position|render|sequence|green-flash`: the sun module from the command line.
//   position     --date ISO8601 --latitude --longitude            -> JSON true elevation/azimuth (NOAA/Meeus)
//   render       --profile --observer-height --elevation-deg ... --out PNG   (sky + sun passes, log display)
//   sequence     ... --from-deg --to-deg --frames N --out-dir DIR [--strip PNG]  (sunset frames, optional strip)
//   green-flash  --profile --observer-height [--descent-rate]      -> JSON extent/duration of the green-only sliver
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common/command.hpp"
#include "image_io.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/sun/green_flash.hpp"
#include "morgana/testkit/sun_offline.hpp"
#include "morgana/sun/solar_position.hpp"

namespace {

using namespace morgana;
constexpr double kArcsec = M_PI / 180.0 / 3600.0;

struct View {
  std::string profile = "standard";
  double observer_height_m = NAN;  // NAN: the profile's default observer
  double azimuth_deg = 270.0, pitch_deg = NAN, fov_deg = 1.5, turbidity = 3.0;
  uint32_t width = 256, height = 256;
};

void add_view_options(CLI::App* cmd, View& v) {
  cmd->add_option("--profile", v.profile, "built-in profile or profile JSON file")->capture_default_str();
  cmd->add_option("--observer-height", v.observer_height_m, "m above the sea (default: the profile's observer)");
  cmd->add_option("--azimuth-deg", v.azimuth_deg, "sun azimuth, clockwise from north")->capture_default_str();
  cmd->add_option("--pitch-deg", v.pitch_deg, "view elevation of the image centre (default: on the sun)");
  cmd->add_option("--fov-deg", v.fov_deg, "vertical field of view [0.05, 120]")->capture_default_str();
  cmd->add_option("--turbidity", v.turbidity, "[1, 10]")->capture_default_str();
  cmd->add_option("--width", v.width, "pixels")->capture_default_str();
  cmd->add_option("--height", v.height, "pixels")->capture_default_str();
}

struct Renderer {
  std::unique_ptr<Context> ctx = Context::create({});
  sun::SunPass pass{*ctx};
  View view;
  atmosphere::RefractionTable table;
  std::unique_ptr<sun::OfflineRenderer> offline;

  explicit Renderer(const View& v) : view(v) {
    require_range("--fov-deg", v.fov_deg, 0.05, 120.0);
    const atmosphere::Profile profile = atmosphere::load_profile(v.profile);
    atmosphere::TableSettings settings;
    settings.observer_height_m = std::isnan(v.observer_height_m) ? profile.default_observer_height_m : v.observer_height_m;
    table = atmosphere::build_refraction_table(profile, settings);
    pass.set_table(table);
    offline = std::make_unique<sun::OfflineRenderer>(*ctx, v.width, v.height);
  }
  double pitch_for(double elevation) const {
    return std::isnan(view.pitch_deg) ? pass.sky_sun_elevation(elevation) : glm::radians(view.pitch_deg);
  }
  // pitch: view elevation (rad) of the image centre.
  io::Image8 render(double elevation_deg, double pitch) {
    const double elevation = glm::radians(elevation_deg);
    Camera camera;
    camera.position = {0.0, 0.0, table.settings.observer_height_m};
    camera.yaw = glm::radians(view.azimuth_deg);
    camera.pitch = pitch;
    camera.fov_y = glm::radians(view.fov_deg);
    camera.aspect = double(view.width) / view.height;
    camera.height_px = view.height;
    offline->set_sky(sky::cook(view.turbidity, 0.1, std::max(0.0, pass.sky_sun_elevation(elevation))));
    const sun::OfflineFrame frame =
        offline->render(pass, {camera.gpu(), elevation, glm::radians(view.azimuth_deg), view.turbidity});
    return {frame.width, frame.height, sun::log_display(frame.rgba)};
  }
};

}  // namespace

void morgana::cli::add_sun_commands(CLI::App& root) {
  CLI::App& sun = add_group(root, "sun", "The sun: position, refracted images, green flash");

  auto pos = std::make_shared<std::tuple<std::string, double, double>>("", 0.0, 0.0);
  CLI::App* position = sun.add_subcommand("position", "True solar elevation/azimuth (NOAA/Meeus) as JSON");
  position->add_option("--date", std::get<0>(*pos), "ISO 8601, e.g. 2026-06-21T19:45:00Z")->required();
  position->add_option("--latitude", std::get<1>(*pos), "deg, north positive")->required();
  position->add_option("--longitude", std::get<2>(*pos), "deg, east positive")->required();
  position->callback([pos] {
    const double jd = sun::parse_iso8601(std::get<0>(*pos), "--date");
    const sun::SolarPosition p = sun::solar_position(jd, std::get<1>(*pos), std::get<2>(*pos));
    nlohmann::json j{{"julian_day", jd},
                     {"elevation_deg", glm::degrees(p.elevation)},
                     {"azimuth_deg", glm::degrees(p.azimuth)},
                     {"declination_deg", glm::degrees(p.declination)},
                     {"equation_of_time_min", p.equation_of_time_min},
                     {"algorithm", "NOAA Solar Calculator (Meeus ch. 25, 28), ~0.01 deg, no refraction"}};
    std::cout << j.dump(2) << "\n";
  });

  struct RenderOptions {
    View view;
    double elevation_deg = 0.0;
    std::string out;
  };
  auto r = std::make_shared<RenderOptions>();
  CLI::App* render = sun.add_subcommand("render", "One frame of the sky and sun passes to a PNG");
  add_view_options(render, r->view);
  render->add_option("--elevation-deg", r->elevation_deg, "true sun elevation")->required();
  render->add_option("--out", r->out, "PNG file")->required();
  render->callback([r] {
    io::check_writable(r->out);
    Renderer renderer(r->view);
    io::write_png(r->out, renderer.render(r->elevation_deg, renderer.pitch_for(glm::radians(r->elevation_deg))));
  });

  struct SequenceOptions {
    View view;
    double from_deg = 0.3, to_deg = -0.3;
    int frames = 5;
    std::string out_dir, strip;
  };
  auto s = std::make_shared<SequenceOptions>();
  CLI::App* sequence = sun.add_subcommand("sequence", "A sunset: frames from one true elevation to another");
  add_view_options(sequence, s->view);
  sequence->add_option("--from-deg", s->from_deg, "true elevation of the first frame")->capture_default_str();
  sequence->add_option("--to-deg", s->to_deg, "true elevation of the last frame")->capture_default_str();
  sequence->add_option("--frames", s->frames, "[1, 200]")->capture_default_str();
  sequence->add_option("--out-dir", s->out_dir, "folder for frame_NN.png")->required();
  sequence->add_option("--strip", s->strip, "also write the frames side by side to this PNG");
  sequence->callback([s] {
    require_range("--frames", s->frames, 1, 200);
    if (!std::filesystem::is_directory(s->out_dir))
      throw InputError("--out-dir = " + s->out_dir + ": not a folder");
    Renderer renderer(s->view);
    // One fixed view for the whole sequence (pitch from the first frame) so the sun moves through it.
    const double pitch = renderer.pitch_for(glm::radians(s->from_deg));
    io::Image8 strip{s->view.width * uint32_t(s->frames), s->view.height, {}};
    strip.rgba.resize(size_t(strip.width) * strip.height * 4);
    for (int f = 0; f < s->frames; ++f) {
      const double e = s->frames == 1 ? s->from_deg : s->from_deg + (s->to_deg - s->from_deg) * f / (s->frames - 1);
      const io::Image8 image = renderer.render(e, pitch);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%02d.png", f);
      io::write_png((std::filesystem::path(s->out_dir) / name).string(), image);
      for (uint32_t y = 0; y < image.height; ++y)
        std::copy_n(&image.rgba[size_t(y) * image.width * 4], image.width * 4,
                    &strip.rgba[(size_t(y) * strip.width + size_t(f) * image.width) * 4]);
      std::cout << name << " true elevation " << e << " deg\n";
    }
    if (!s->strip.empty()) io::write_png(s->strip, strip);
  });

  struct FlashOptions {
    std::string profile = "standard";
    double observer_height_m = NAN, descent_rate = 0.25;
  };
  auto g = std::make_shared<FlashOptions>();
  CLI::App* flash = sun.add_subcommand("green-flash", "Extent and duration of the green-only sliver (JSON)");
  flash->add_option("--profile", g->profile, "built-in profile or profile JSON file")->capture_default_str();
  flash->add_option("--observer-height", g->observer_height_m, "m above the sea (default: the profile's observer)");
  flash->add_option("--descent-rate", g->descent_rate, "the sun's vertical speed, deg/min (0.25: equator, equinox)")
      ->capture_default_str();
  flash->callback([g] {
    const atmosphere::Profile profile = atmosphere::load_profile(g->profile);
    atmosphere::TableSettings settings;
    settings.observer_height_m = std::isnan(g->observer_height_m) ? profile.default_observer_height_m : g->observer_height_m;
    require_range("--observer-height", settings.observer_height_m, 0.0, 10000.0);
    const atmosphere::RefractionTable table = atmosphere::build_refraction_table(profile, settings);
    const sun::GreenFlash flash = sun::measure_green_flash(table, sky::kSolarRadius, g->descent_rate);
    nlohmann::json j{{"profile", g->profile},
                     {"observer_height_m", settings.observer_height_m},
                     {"red_nm", flash.red_nm},
                     {"green_nm", flash.green_nm},
                     {"green_only_true_extent_arcsec", flash.true_extent / kArcsec},
                     {"green_only_duration_s", flash.duration_s},
                     {"descent_rate_deg_per_min", g->descent_rate},
                     {"green_sliver_height_arcsec", flash.sliver_height / kArcsec}};
    j["bands"] = nlohmann::json::array();
    for (const sun::BandLastLight& b : flash.bands)
      j["bands"].push_back({{"wavelength_nm", b.wavelength_nm},
                            {"last_light_true_altitude_arcmin", glm::degrees(b.lowest_true_altitude) * 60.0},
                            {"seen_at_apparent_altitude_arcmin", glm::degrees(b.apparent_altitude) * 60.0}});
    std::cout << j.dump(2) << "\n";
  });
}
