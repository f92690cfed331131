#include "morgana/sun/sun_reference.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "gpu_layout.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::sun {
namespace {

glsl::vec4 ray_sample(const atmosphere::RefractionTable& table, std::size_t band, double apparent) {
  const atmosphere::TableSample s = table.lookup(band, apparent);
  return {s.true_altitude, static_cast<double>(static_cast<int>(s.status)), s.air_mass, s.minimum_height_m};
}

// The shader's per-pixel sum over bands (in increasing wavelength) from their table samples at the pixel's altitude;
// the gamut clip.
glm::dvec3 pixel_rgb(const std::vector<glsl::SunBandGpu>& bands, const std::vector<glsl::vec4>& rays, double azimuth,
                     const glsl::SunDisc& sun, double pixel_angle) {
  const glsl::vec4 none(0.0, glsl::REFRACTION_SEA, 0.0, 0.0);
  glm::dvec3 rgb(0.0);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const glsl::vec4& lower = b > 0 ? rays[b - 1] : none;
    const glsl::vec4& upper = b + 1 < rays.size() ? rays[b + 1] : none;
    rgb += glsl::sun_band_radiance(bands[b], rays[b], azimuth, sun, pixel_angle, glsl::sun_band_spread(lower, rays[b], upper));
  }
  return glm::max(rgb, glm::dvec3(0.0));
}

std::vector<glsl::SunBandGpu> gpu_bands(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands) {
  std::vector<glsl::SunBandGpu> out;
  for (const SunBand& band : bands) out.push_back(band_gpu<glsl::SunBandGpu>(band, table));
  return out;
}

std::vector<glsl::vec4> ray_samples(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                                    double apparent_altitude) {
  std::vector<glsl::vec4> rays;
  for (const SunBand& band : bands) rays.push_back(ray_sample(table, band.table_row, apparent_altitude));
  return rays;
}

}  // namespace

glm::dvec3 sun_image_rgb(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                         double apparent_altitude, double azimuth, double sun_elevation, double sun_azimuth,
                         double pixel_angle) {
  return pixel_rgb(gpu_bands(table, bands), ray_samples(table, bands, apparent_altitude), azimuth,
                   glsl::SunDisc{sun_elevation, sun_azimuth, sky::kSolarRadius}, pixel_angle);
}

glm::dvec3 sun_image_irradiance(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                                const ApparentBox& box, double sun_elevation, double sun_azimuth, int cells) {
  require_range("sun image irradiance cells", cells, 1, 4096);
  glm::dvec3 e(0.0);
  if (box.empty) return e;
  const std::vector<glsl::SunBandGpu> gpu = gpu_bands(table, bands);
  const glsl::SunDisc sun{sun_elevation, sun_azimuth, sky::kSolarRadius};
  const double d_altitude = (box.altitude_hi - box.altitude_lo) / cells, d_azimuth = 2.0 * box.azimuth_half_width / cells;
  for (int i = 0; i < cells; ++i) {
    const double altitude = box.altitude_lo + (i + 0.5) * d_altitude;
    const std::vector<glsl::vec4> rays = ray_samples(table, bands, altitude);  // one row: the lookups once
    const double cell_angle = std::max(d_altitude, d_azimuth * std::cos(altitude));
    // The box is centred on the sun's azimuth and a pixel's radiance depends on the azimuth difference only
    // through the haversine (even): each column left of the centre stands for its mirror image too.
    for (int j = 0; j < (cells + 1) / 2; ++j) {
      const double mirrored = 2 * j + 1 == cells ? 1.0 : 2.0;
      e += pixel_rgb(gpu, rays, box.azimuth - box.azimuth_half_width + (j + 0.5) * d_azimuth, sun, cell_angle) *
           (mirrored * std::cos(altitude) * d_altitude * d_azimuth);
    }
  }
  return e;
}

bool band_sees_disc(const atmosphere::RefractionTable& table, std::size_t band, double apparent_altitude,
                    double azimuth, double sun_elevation, double sun_azimuth) {
  const glsl::vec4 ray = ray_sample(table, band, apparent_altitude);
  return ray.y == glsl::REFRACTION_ESCAPED &&
         glsl::sun_angular_distance(ray.x, azimuth, sun_elevation, sun_azimuth) < sky::kSolarRadius;
}

}  // namespace morgana::sun
