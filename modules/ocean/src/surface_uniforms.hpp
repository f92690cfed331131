#pragma once
// The surface pass's std140 uniform block, field for field as OceanSurfaceUniforms in
// shaders/ocean/ocean_surface_layout.glsl (vec4s, or a vec3 and a float sharing 16 bytes, after the camera, so
// std140 adds no padding).
#include <cstddef>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "morgana/engine/camera.hpp"
#include "morgana/ocean/ocean_surface_pass.hpp"
#include "surface_grid.hpp"

namespace morgana::ocean::detail {

struct SurfaceUniforms {
  CameraGpu camera;
  glm::vec4 sun_direction, sun_radiance;
  glm::vec3 sun_optical_depth;
  float sun_angular_radius;
  glm::vec4 sun_image, sky_irradiance, sea_colour, wind, grid, grid_uv, horizon, axis_start, axis_step,
      axis_first_texel, axis_end, bennett, unresolved, patch_m, wavelength_m, resolved_along, resolved_across, depth, eye_patch_x, eye_patch_y;
};
static_assert(sizeof(SurfaceUniforms) == 64 + 23 * 16);
static_assert(offsetof(SurfaceUniforms, sun_image) == 64 + 3 * 16);  // the vec3 + float pair is one std140 vec4

struct SurfaceSetup {
  SurfaceUniforms uniforms{};
  GridLayout grid;
  std::uint32_t max_rows = 0;  // rows the index buffer must hold for this camera and cell size
};

// Exported for the test kit's surface preview, which draws the sea with this block.
// Validates the frame (InputError) and fills the uniform block and the grid for this frame.
MORGANA_API SurfaceSetup surface_setup(const OceanWavesOutputs& waves, const atmosphere::RefractionTable& table,
                                       const SurfaceFrame& frame);

}  // namespace morgana::ocean::detail
