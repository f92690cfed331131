#pragma once
// The surface pass's std140 uniform block, field for field as OceanSurfaceUniforms in
// shaders/ocean/ocean_surface_layout.glsl (each vec3 or vec2 pair followed by the scalars that fill its 16 bytes,
// so std140 adds no padding).
#include <cstddef>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "morgana/engine/camera.hpp"
#include "morgana/ocean/ocean_surface_pass.hpp"
#include "surface_grid.hpp"

namespace morgana::ocean::detail {

struct SurfaceUniforms {
  CameraGpu camera;
  glm::vec3 sun_direction;
  float sun_true_altitude;
  glm::vec3 sun_radiance;
  float sun_reference_air_mass;
  glm::vec3 sun_optical_depth;
  float sun_angular_radius;
  glm::vec2 sun_image_altitudes;
  float sun_table_row, sun_image_visible;
  glm::vec3 sky_irradiance;
  float foam_albedo;
  glm::vec3 sea_colour;
  float choppiness;
  glm::vec2 downwind;
  float foam_jacobian, observer_height;
  glm::vec2 grid_size;
  float grid_cell_angle, sea_horizon;
  glm::vec2 grid_origin_uv, grid_step_uv;
  glm::vec4 axis_start, axis_step, axis_first_texel;
  float axis_end, axis_last_texel, earth_radius, variance_floor;
  glm::vec4 bennett;
  glm::vec2 unresolved_slope_variance, depth_projection;
  glm::vec4 patch_m, wavelength_m, resolved_along, resolved_across, eye_patch_x, eye_patch_y;
  glm::vec4 haze_rayleigh, haze_aerosol;
  glm::vec4 sun_limb_darkening[6];  // xyz: the disc's limb coefficient c_i per channel (SunLight::limb_darkening)
  float underlay, underlay_depth, pre_exposure, block_end;  // the draw (ocean_surface_layout.glsl)
};
static_assert(sizeof(SurfaceUniforms) == 64 + 30 * 16);
static_assert(offsetof(SurfaceUniforms, sun_limb_darkening) == 64 + 23 * 16);
// std140 places a vec2 at a multiple of 8 and a vec3/vec4 at a multiple of 16: the C++ offsets must agree.
static_assert(offsetof(SurfaceUniforms, sun_image_altitudes) == 64 + 3 * 16);
static_assert(offsetof(SurfaceUniforms, downwind) == 64 + 6 * 16);
static_assert(offsetof(SurfaceUniforms, grid_origin_uv) == 64 + 8 * 16);
static_assert(offsetof(SurfaceUniforms, axis_start) == 64 + 9 * 16);
static_assert(offsetof(SurfaceUniforms, bennett) == 64 + 13 * 16);
static_assert(offsetof(SurfaceUniforms, unresolved_slope_variance) == 64 + 14 * 16);
static_assert(offsetof(SurfaceUniforms, patch_m) == 64 + 15 * 16);

struct SurfaceSetup {
  SurfaceUniforms uniforms{};
  GridLayout grid;
  std::uint32_t max_rows = 0;  // rows the index buffer must hold for this camera and cell size
  // The underlay draw: the undisplaced sea on a grid of kUnderlayCellFactor x the cells, just in front of the far
  // value, drawn without indices (6 vertices a cell).
  SurfaceUniforms underlay{};
  std::uint32_t underlay_vertices = 0;
};
inline constexpr double kUnderlayCellFactor = 4.0;

// Exported for the test kit's surface preview, which draws the sea with this block.
// Validates the frame (InputError) and fills the uniform block and the grid for this frame.
MORGANA_API SurfaceSetup surface_setup(const OceanWavesOutputs& waves, const atmosphere::RefractionTable& table,
                                       const SurfaceFrame& frame);

}  // namespace morgana::ocean::detail
