#include "morgana/sun/sun_reference.hpp"

#include <glm/common.hpp>

#include "gpu_layout.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::sun {
namespace {

glsl::vec4 ray_sample(const atmosphere::RefractionTable& table, std::size_t band, double apparent) {
  const atmosphere::TableSample s = table.lookup(band, apparent);
  return {s.true_altitude, static_cast<double>(static_cast<int>(s.status)), s.air_mass, s.minimum_height_m};
}

}  // namespace

glm::dvec3 sun_image_rgb(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                         double apparent_altitude, double azimuth, double sun_elevation, double sun_azimuth,
                         double pixel_angle) {
  const glsl::SunDisc sun{sun_elevation, sun_azimuth, sky::kSolarRadius};
  glm::dvec3 rgb(0.0);
  for (const SunBand& band : bands)
    rgb += glsl::sun_band_radiance(band_gpu<glsl::SunBandGpu>(band, table), ray_sample(table, band.table_row, apparent_altitude),
                                   azimuth, sun, pixel_angle);
  return glm::max(rgb, glm::dvec3(0.0));  // the shader's gamut clip
}

bool band_sees_disc(const atmosphere::RefractionTable& table, std::size_t band, double apparent_altitude,
                    double azimuth, double sun_elevation, double sun_azimuth) {
  const glsl::vec4 ray = ray_sample(table, band, apparent_altitude);
  return ray.y == glsl::REFRACTION_ESCAPED &&
         glsl::sun_angular_distance(ray.x, azimuth, sun_elevation, sun_azimuth) < sky::kSolarRadius;
}

}  // namespace morgana::sun
