#pragma once
// The sun pass's per-pixel formula on the CPU in double (shaders/common/sun_image.glsl compiled as C++, the table's
// own lookup): the reference the GPU tests compare with, and what measurements use.
#include <vector>

#include <glm/vec3.hpp>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/sun/sun_bands.hpp"
#include "morgana/sun/sun_extent.hpp"

namespace morgana::sun {

// Linear sRGB radiance of the sun's images seen at (apparent altitude, azimuth), rad, for a sun at true
// (sun_elevation, sun_azimuth); pixel_angle (> 0) sets the anti-aliased edge as in the shader; clipped to >= 0.
MORGANA_API glm::dvec3 sun_image_rgb(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                                     double apparent_altitude, double azimuth, double sun_elevation, double sun_azimuth,
                                     double pixel_angle);

// The integral of sun_image_rgb over the apparent box (its solid angle, cos(altitude) d altitude d azimuth):
// the irradiance of the images on a surface facing them. Midpoint rule, cells x cells, each pixel's edge
// anti-aliased over its cell (which keeps the disc's area to first order); the table looked up once per row.
// cells in [1, 4096], else InputError.
MORGANA_API glm::dvec3 sun_image_irradiance(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                                            const ApparentBox& box, double sun_elevation, double sun_azimuth,
                                            int cells);

// Whether band `band` sees the inside of the disc (gamma < radius) at that apparent direction.
MORGANA_API bool band_sees_disc(const atmosphere::RefractionTable& table, std::size_t band, double apparent_altitude,
                                double azimuth, double sun_elevation, double sun_azimuth);

}  // namespace morgana::sun
