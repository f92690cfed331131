#version 450
// The sky pass's fragment half on the dome (sun_sky_dome.vert): the interpolated radiance, alpha 1 = sky, alpha 0
// below the green band's sea horizon (the ocean's), as sun_sky.frag.
layout(push_constant) uniform SkyDomePush {
  vec4 camera[4];
  vec4 sun;
  ivec4 grid;
  ivec4 windows;
  vec4 skirt;  // x: the dome's skirt, y: pre-exposure (radiance factor)
} pc;

layout(location = 0) in vec4 radiance_height;
layout(location = 0) out vec4 colour;

void main() { colour = vec4(radiance_height.rgb * pc.skirt.y, radiance_height.a >= pc.sun.w ? 1.0 : 0.0); }
