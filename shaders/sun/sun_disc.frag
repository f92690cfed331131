#version 450
// The sun pass: drawn only inside the scissor rectangle that bounds the sun's apparent images; adds the
// refracted, extinguished disc to the HDR target (premultiplied "over" with alpha 0 = additive, the sky pass's
// sea mask in alpha is kept).
#extension GL_GOOGLE_include_directive : require
#include "common/glsl_prelude.glsl"
#include "common/hosek_wilkie.glsl"
#include "common/hosek_wilkie_sun.glsl"
#include "common/refraction_table.glsl"
#include "common/camera.glsl"
#define SUN_TABLE_BUFFER_BINDING 0
#define SUN_TABLE_TEXTURE_BINDING 1
#include "common/sun_image.glsl"

// 96 bytes with the quad (sun_disc.vert); host mirror: modules/sun/src/gpu_layout.hpp (DiscPush).
layout(push_constant) uniform DiscPush {
  CameraGpu camera;  // position.w: pixel angular size (rad)
  SunDisc sun;       // std430: 12 bytes at offset 64; the quad's rectangle follows at 80 (sun_disc.vert)
  float pre_exposure;  // radiance factor (Renderer::pre_exposure)
} pc;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;

void main() {
  vec3 direction = camera_ray(pc.camera, uv);
  colour = vec4(sun_image_radiance(direction, pc.sun, pc.camera.position.w) * pc.pre_exposure, 0.0);
}
