#version 450
// A host's opaque geometry for the split-frame tests: an axis-aligned box drawn with the host's own matrix, 36
// vertices from gl_VertexIndex (no vertex buffer).
layout(push_constant) uniform HostBoxPush {
  mat4 clip_from_world;
  vec4 centre;       // xyz: box centre (world, m)
  vec4 half_extent;  // xyz: half sizes (m)
  vec4 radiance;     // rgb: the colour written (already multiplied by the frame's pre-exposure), a: 1
} pc;

layout(location = 0) flat out vec3 face_radiance;

void main() {
  // Two triangles per face; corner bits (x, y, z) of the unit cube.
  const int corners[36] = int[](0, 1, 3, 0, 3, 2,  4, 6, 7, 4, 7, 5,  0, 4, 5, 0, 5, 1,
                                2, 3, 7, 2, 7, 6,  0, 2, 6, 0, 6, 4,  1, 5, 7, 1, 7, 3);
  int corner = corners[gl_VertexIndex];
  vec3 unit = vec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1) * 2.0 - 1.0;
  vec3 world = pc.centre.xyz + unit * pc.half_extent.xyz;
  gl_Position = pc.clip_from_world * vec4(world, 1.0);
  face_radiance = pc.radiance.rgb;
}
