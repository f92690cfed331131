#include "morgana/sun/sun_directional_light.hpp"

#include <cmath>

#include "morgana/engine/camera.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/solar.hpp"
#include "morgana/sun/sun_extent.hpp"
#include "morgana/sun/sun_reference.hpp"

namespace morgana::sun {

double apparent_disc_centre_elevation(const atmosphere::RefractionTable& table, double true_elevation) {
  const std::size_t green = table.green_band();
  const auto images = table.apparent_intervals_imaging(green, true_elevation, true_elevation);
  if (!images.empty()) return images.back()[1];
  const double horizon = table.sea_horizon[green];
  return true_elevation + (horizon - table.lookup(green, horizon + 1e-7).true_altitude);
}

SunDirectionalLight sun_directional_light(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                                          double true_elevation, double azimuth, int irradiance_cells) {
  require_range("sun true elevation (rad)", true_elevation, -M_PI / 2, M_PI / 2);
  return sun_directional_light(table, bands, true_elevation, azimuth,
                               apparent_box(table, bands, true_elevation, azimuth, sky::kSolarRadius, 0.0),
                               irradiance_cells);
}

SunDirectionalLight sun_directional_light(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                                          double true_elevation, double azimuth, const ApparentBox& box,
                                          int irradiance_cells) {
  require_range("sun true elevation (rad)", true_elevation, -M_PI / 2, M_PI / 2);
  require_range("sun azimuth (rad)", azimuth, -4.0 * M_PI, 4.0 * M_PI);
  require_range("irradiance_cells", irradiance_cells, 1, 1024);
  SunDirectionalLight light;
  light.apparent_elevation = apparent_disc_centre_elevation(table, true_elevation);
  light.direction = direction_from_angles(azimuth, light.apparent_elevation);
  light.solid_angle = 2.0 * M_PI * (1.0 - std::cos(sky::kSolarRadius));
  light.visible = !box.empty;
  if (!light.visible) return light;
  // The sun pass's pixel at the disc centre (an edge far narrower than the disc: no anti-aliasing there).
  light.radiance = sun_image_rgb(table, bands, light.apparent_elevation, azimuth, true_elevation, azimuth, 1e-9);
  light.irradiance = sun_image_irradiance(table, bands, box, true_elevation, azimuth, irradiance_cells);
  return light;
}

}  // namespace morgana::sun
