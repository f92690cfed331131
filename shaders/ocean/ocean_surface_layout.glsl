// The surface pass's uniform block (std140), mirrored by morgana::ocean::SurfaceUniforms
// (modules/ocean/src/surface_uniforms.hpp). Frame: world (x east, y north, z up, metres); "wind frame" = (downwind,
// across wind). The grid is rows x columns of vertices in screen uv from (grid_origin) with steps grid_step.
#include "common/camera.glsl"

struct OceanSurfaceUniforms {
  CameraGpu camera;
  vec4 sun_direction;     // xyz: true direction to the sun's centre (unit); w: its true altitude (rad)
  vec4 sun_radiance;      // rgb: disc radiance extinguished at the reference air mass; w: that air mass
  vec3 sun_optical_depth; // extinction per unit relative air mass
  float sun_angular_radius;  // rad (std140 packs it after the vec3: the pair is one vec4's 16 bytes)
  vec4 sun_image;         // x, y: apparent-altitude interval of the sun's image (rad); z: table row; w: 1 if any
  vec4 sky_irradiance;    // rgb: irradiance of the sky on the sea (sky units x sr); w: unused
  vec4 sea_colour;        // rgb: water-body reflectance (L_sea = colour E / pi, eq. 3.18); w: foam albedo
  vec4 wind;              // xy: downwind unit vector; z: choppiness; w: Jacobian below which waves break (foam)
  vec4 grid;              // x: columns, y: rows, z: cell angular size (rad), w: observer height (m)
  vec4 grid_uv;           // xy: uv of vertex (0, 0); zw: uv step per column / row
  vec4 horizon;           // x: sea horizon (apparent altitude, rad); y: Earth radius (m)
  vec4 axis_start;        // refraction table axis (common/refraction_table.glsl)
  vec4 axis_step;
  vec4 axis_first_texel;
  vec4 axis_end;          // x: end (rad), y: last texel
  vec4 bennett;           // pressure (hPa), temperature (degC), refraction scale, air-mass scale of the row
  vec4 unresolved;        // xy: slope variance beyond the cascades (wind frame); z: variance floor; w: unused
  vec4 patch_m;           // per cascade (up to 4)
  vec4 wavelength_m;      // per cascade: representative wavelength for the filters (eqs. 3.8, 3.10)
  vec4 resolved_along;    // per cascade: resolved slope variance along the wind
  vec4 resolved_across;   // per cascade: across the wind
  vec4 depth;             // xy: z_clip = x w + y, the host's depth buffer convention (Camera::depth_projection)
  vec4 eye_patch_x;       // per cascade: the eye's world x / patch_m, its fraction (computed in double)
  vec4 eye_patch_y;       // the same for y
};

layout(std140, set = 0, binding = 0) uniform SurfaceBlock { OceanSurfaceUniforms surface; };
layout(set = 0, binding = 1) uniform sampler2DArray ocean_field;

// Two layers per cascade. Taken from the texture, not from the uniform block: lavapipe inlines uniforms that bound
// loops and re-optimises the shader at every draw (measured: ~2 ms per draw for the sun pass's band loop).
int ocean_cascade_count() { return textureSize(ocean_field, 0).z / 2; }
layout(set = 0, binding = 2) uniform sampler2D sky_texture;
layout(set = 0, binding = 3) uniform sampler2D refraction_table;

RefractionAxis surface_axis() {
  RefractionAxis axis;
  axis.start = surface.axis_start;
  axis.step = surface.axis_step;
  axis.first_texel = surface.axis_first_texel;
  axis.end = surface.axis_end.x;
  axis.last_texel = surface.axis_end.y;
  return axis;
}

OceanSunImage surface_sun() {
  OceanSunImage sun;
  sun.axis = surface_axis();
  sun.row = int(surface.sun_image.z);
  sun.bennett = surface.bennett;
  sun.observer_height = surface.grid.w;
  sun.true_altitude = surface.sun_direction.w;
  sun.angular_radius = surface.sun_angular_radius;
  sun.radiance = surface.sun_radiance.rgb;
  sun.reference_air_mass = surface.sun_radiance.w;
  sun.optical_depth = surface.sun_optical_depth;
  return sun;
}

// Where the sea point `offset` metres from the point under the eye samples cascade c's field: the eye's place in
// the patch comes in double from the host, so the waves stay exact far from the world's origin.
vec2 cascade_uv(int c, vec2 offset) {
  return vec2(surface.eye_patch_x[c], surface.eye_patch_y[c]) + offset / surface.patch_m[c];
}

// The view geometry at the sea (vertex -> fragment): the sea point, the local view, the ray's bending.
// Filter weight of cascade c for a cell or footprint of `size` metres ([Zhang 2015] eqs. 3.8, 3.10).
float cascade_weight(int c, float size) { return ocean_filter_weight(surface.wavelength_m[c], size); }
