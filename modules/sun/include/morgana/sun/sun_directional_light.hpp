#pragma once
// The sun as a host's directional light (docs/design.md §8.5): the direction of the disc centre the viewer sees
// (through the refraction table), the radiance the sun pass draws there, and the irradiance of the whole image.
#include <vector>

#include <glm/vec3.hpp>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/sun/sun_bands.hpp"
#include "morgana/sun/sun_extent.hpp"

namespace morgana::sun {

// Apparent elevation (rad) of the disc centre in the green band (its highest image); the sun below the sea
// horizon: the true elevation plus the refraction at the green band's sea horizon. The sky is cooked for it so the
// circumsolar glow centres on the disc that is seen (SunPass::sky_sun_elevation).
MORGANA_API double apparent_disc_centre_elevation(const atmosphere::RefractionTable& table, double true_elevation);

struct SunDirectionalLight {
  glm::dvec3 direction{0.0, 0.0, 1.0};  // unit, towards the apparent disc centre (x east, y north, z up)
  double apparent_elevation = 0.0;      // rad
  glm::dvec3 radiance{0.0};             // linear sRGB (sky model units) at the disc centre, as the sun pass draws it
  double solid_angle = 0.0;             // sr, of the unrefracted disc (angular radius sky::kSolarRadius)
  glm::dvec3 irradiance{0.0};           // sky units x sr on a surface facing the light: the sun pass's radiance
                                        // integrated over the images it draws (limb darkening, flattening, setting)
  bool visible = false;                 // false: below the sea horizon in every band (radiance, irradiance 0)
};

// Cells of the irradiance quadrature across the image's apparent box, per axis (sun_image_irradiance): within
// 0.2% of the brightest channel of a 4x finer rule (tests/unit/sun/sun_directional_light_test.cpp).
inline constexpr int kSunIrradianceCells = 32;

// For a sun at true (elevation, azimuth), rad, with the bands of sun_bands(table.bands_nm, turbidity). The images'
// apparent box (apparent_box with no margin) is most of the cost (~1.5 ms on lavapipe's 2 cores: every band's
// table scanned).
MORGANA_API SunDirectionalLight sun_directional_light(const atmosphere::RefractionTable& table,
                                                      const std::vector<SunBand>& bands, double true_elevation,
                                                      double azimuth, int irradiance_cells = kSunIrradianceCells);
// The same with the box given: a frame has it already (SunPass::apparent_extent; its margin of a few pixels only
// widens the quadrature's box).
MORGANA_API SunDirectionalLight sun_directional_light(const atmosphere::RefractionTable& table,
                                                      const std::vector<SunBand>& bands, double true_elevation,
                                                      double azimuth, const ApparentBox& box,
                                                      int irradiance_cells = kSunIrradianceCells);

}  // namespace morgana::sun
