// The surface pass's uniform block (std140), mirrored by morgana::ocean::SurfaceUniforms
// (modules/ocean/src/surface_uniforms.hpp). Frame: world (x east, y north, z up, metres); "wind frame" = (downwind,
// across wind). The grid is rows x columns of vertices in screen uv from grid_origin_uv with steps grid_step_uv.
#include "common/camera.glsl"

// std140: each vec3 or vec2 pair is followed by the scalars that fill its 16 bytes, so the block has no padding.
struct OceanSurfaceUniforms {
  CameraGpu camera;
  vec3 sun_direction;        // true direction to the sun's centre (unit)
  float sun_true_altitude;   // rad
  vec3 sun_radiance;         // disc radiance extinguished at the reference air mass
  float sun_reference_air_mass;
  vec3 sun_optical_depth;    // extinction per unit relative air mass
  float sun_angular_radius;  // rad
  vec2 sun_image_altitudes;  // apparent-altitude interval of the sun's images (rad)
  float sun_table_row;       // the table row (band) the sea's sun lookups use
  float sun_image_visible;   // 1 if the interval holds any image, else 0
  vec3 sky_irradiance;       // irradiance of the sky on the sea (sky units x sr)
  float foam_albedo;
  vec3 sea_colour;           // water-body reflectance (L_sea = colour E / pi, eq. 3.18)
  float choppiness;          // the waves' lambda
  vec2 downwind;             // unit vector the wind blows towards
  float foam_jacobian;       // Jacobian below which waves break (foam)
  float observer_height;     // m: the refraction table's, where the rays start
  vec2 grid_size;            // columns, rows of grid vertices
  float grid_cell_angle;     // rad: a cell's angular size
  float sea_horizon;         // apparent altitude of the sea horizon (rad)
  vec2 grid_origin_uv;       // uv of vertex (0, 0)
  vec2 grid_step_uv;         // uv step per column / row
  vec4 axis_start;           // refraction table axis (common/refraction_table.glsl), per segment
  vec4 axis_step;
  vec4 axis_first_texel;
  float axis_end;            // rad
  float axis_last_texel;
  float earth_radius;        // m
  float variance_floor;      // slope variance floor of the BRDF
  vec4 bennett;              // pressure (hPa), temperature (degC), refraction scale, air-mass scale of the row
  vec2 unresolved_slope_variance;  // beyond the cascades (wind frame: along, across)
  vec2 depth_projection;     // z_clip = x w + y, the host's depth buffer convention (Camera::depth_projection)
  vec4 patch_m;              // per cascade (up to 4)
  vec4 wavelength_m;         // per cascade: representative wavelength for the filters (eqs. 3.8, 3.10)
  vec4 resolved_along;       // per cascade: resolved slope variance along the wind
  vec4 resolved_across;      // per cascade: across the wind
  vec4 eye_patch_x;          // per cascade: the eye's world x / patch_m, its fraction (computed in double)
  vec4 eye_patch_y;          // the same for y
  vec4 haze_rayleigh;        // xyz: sea-level Rayleigh scattering per channel (1/m; 0: no haze), w: scale height (m)
  vec4 haze_aerosol;         // xyz: sea-level aerosol extinction per channel (1/m), w: scale height (m)
  vec4 sun_limb_darkening[6];  // xyz: the disc's limb darkening sum_i c_i mu^i, coefficient c_i per channel
  // The draw: the sea (underlay 0) or the underlay (1: the undisplaced sea behind the sea, at underlay_depth in
  // NDC), and the pre-exposure (the factor every radiance written is multiplied by).
  float underlay;
  float underlay_depth;
  float pre_exposure;
  float block_end;           // pads the block to its std140 size (unread)
};

layout(std140, set = 0, binding = 0) uniform SurfaceBlock { OceanSurfaceUniforms surface; };
layout(set = 0, binding = 1) uniform sampler2DArray ocean_field;

// Two layers per cascade. Taken from the texture, not from the uniform block: lavapipe inlines uniforms that bound
// loops and re-optimises the shader at every draw (measured: ~2 ms per draw for the sun pass's band loop).
int ocean_cascade_count() { return textureSize(ocean_field, 0).z / 2; }
layout(set = 0, binding = 2) uniform sampler2D sky_texture;
layout(set = 0, binding = 3) uniform sampler2D refraction_table;

RefractionAxis surface_axis() {
  return RefractionAxis(surface.axis_start, surface.axis_step, surface.axis_first_texel, surface.axis_end,
                        surface.axis_last_texel);
}

OceanSunImage surface_sun() {
  return OceanSunImage(surface_axis(), int(surface.sun_table_row), surface.bennett, surface.observer_height,
                       surface.sun_true_altitude, surface.sun_angular_radius, surface.sun_radiance,
                       surface.sun_reference_air_mass, surface.sun_optical_depth);
}

// Where the sea point `offset` metres from the point under the eye samples cascade c's field: the eye's place in
// the patch comes in double from the host, so the waves stay exact far from the world's origin.
vec2 cascade_uv(int c, vec2 offset) {
  return vec2(surface.eye_patch_x[c], surface.eye_patch_y[c]) + offset / surface.patch_m[c];
}

// The view geometry at the sea (vertex -> fragment): the sea point, the local view, the ray's bending.
// Filter weight of cascade c for a cell or footprint of `size` metres ([Zhang 2015] eqs. 3.8, 3.10).
float cascade_weight(int c, float size) { return ocean_filter_weight(surface.wavelength_m[c], size); }
