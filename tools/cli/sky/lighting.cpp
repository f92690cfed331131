// `morgana sky lighting --scene S [--distance-m D --azimuth-deg A --elevation-deg E]`: the frame's lighting for a
// host's objects (scene::frame_lighting) as JSON, and the haze to one point.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "morgana/engine/camera.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/scene/frame_lighting.hpp"
#include "common/command.hpp"
#include "sky/sky.hpp"

namespace {

struct Options {
  std::string scene = "default";
  std::optional<double> distance_m;  // the haze to a point: only with a distance
  double azimuth_deg = 0, elevation_deg = 0;
};

nlohmann::json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

void run(const Options& o) {
  using namespace morgana;
  const scene::FrameLighting lighting = scene::frame_lighting(scene::load_scene(o.scene));
  nlohmann::json out = {{"scene", o.scene}, {"sun_direction", vec(lighting.sun.direction)},
      {"sun_apparent_elevation_deg", lighting.sun.apparent_elevation * 180.0 / M_PI},
      {"sun_radiance", vec(lighting.sun.radiance)}, {"sun_solid_angle_sr", lighting.sun.solid_angle},
      {"sun_irradiance", vec(lighting.sun.irradiance)}, {"sun_visible", lighting.sun.visible}};
  nlohmann::json sh = nlohmann::json::array();
  for (const glm::dvec3& c : lighting.sky.radiance.coefficients) sh.push_back(vec(c));
  out["sky_sh9"] = sh;
  out["sky_irradiance_up"] = vec(lighting.sky.up_irradiance);
  out["sea_radiance"] = vec(lighting.sky.sea_radiance);
  out["sea_level_extinction_per_m"] = vec(lighting.haze.sea_level_extinction);
  if (o.distance_m) {
    require_range("--azimuth-deg", o.azimuth_deg, -360.0, 360.0);
    require_range("--elevation-deg", o.elevation_deg, -90.0, 90.0);
    const double distance_m = *o.distance_m;
    if (!(distance_m >= 0.0)) throw InputError("--distance-m = " + std::to_string(distance_m) + " must be >= 0");
    const sky::Haze haze = scene::haze_to_point(
        lighting, direction_from_angles(o.azimuth_deg * M_PI / 180.0, o.elevation_deg * M_PI / 180.0), distance_m);
    out["distance_m"] = distance_m;
    out["transmittance"] = vec(haze.transmittance);
    out["inscatter"] = vec(haze.inscatter);
  }
  std::cout << out.dump(2) << "\n";
}

void declare(CLI::App& cmd, Options& o) {
  cmd.add_option("--scene", o.scene, "built-in scene name or scene JSON file")->capture_default_str();
  CLI::Option* distance = cmd.add_option("--distance-m", o.distance_m, "distance from the eye to the point, >= 0");
  cmd.add_option("--azimuth-deg", o.azimuth_deg, "azimuth of the point, clockwise from north, -360..360")
      ->needs(distance);
  cmd.add_option("--elevation-deg", o.elevation_deg, "elevation of the point, -90..90")->needs(distance);
}

}  // namespace

void morgana::cli::add_sky_lighting_command(CLI::App& sky) {
  add_command<Options>(
      sky, "lighting",
      "The frame's lighting for host objects as JSON: the sun as a directional light (apparent direction, disc-centre "
      "radiance, irradiance, visibility; linear sRGB in the sky model's units), the sky and sea as SH9 (9 x RGB, "
      "[Ramamoorthi & Hanrahan 2001]), the up irradiance; with --distance-m the haze to that point",
      declare, run);
}
