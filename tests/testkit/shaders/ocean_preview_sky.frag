#version 450
// The background of the sea's preview renders (tests, bench; the frame's own sky and sun passes live in the sky
// and sun modules): the sky texture along each pixel's ray and the refracted sun's image, row by row through the
// same table and the same ocean_sun_image_row() the glitter uses. Below the sea horizon it writes black.
#extension GL_GOOGLE_include_directive : require
#include "common/glsl_prelude.glsl"
#include "common/refraction_table.glsl"
#include "common/hosek_wilkie.glsl"
#include "common/sky_texture.glsl"
#include "common/ocean_brdf.glsl"
#include "common/ocean_sun_image.glsl"
#include "ocean/ocean_surface_layout.glsl"

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 out_colour;

void main() {
  vec3 ray = camera_ray(surface.camera, uv);
  float apparent = asin(clamp(ray.z, -1.0, 1.0));
  if (apparent < surface.sea_horizon) {
    out_colour = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 colour = sample_sky(sky_texture, ray, surface.sun_direction);
  float half_width, chord;
  vec3 radiance;  // the disc-centre radiance: the preview draws the disc without limb darkening
  if (ocean_sun_image_row(refraction_table, surface_sun(), apparent, surface.sun_true_altitude, half_width, chord,
                          radiance)) {
    float horizontal = length(ray.xy) * length(surface.sun_direction.xy);
    float offset = acos(clamp(dot(ray.xy, surface.sun_direction.xy) / max(horizontal, 1e-12), -1.0, 1.0));
    if (offset <= half_width) colour += radiance;
  }
  out_colour = vec4(min(colour, vec3(65504.0)), 1.0);  // RGBA16F's largest finite value
}
