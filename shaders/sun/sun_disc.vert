#version 450
// The disc's quad: only the pixels of the rectangle bounding the sun's images are rasterised, inside the sky's
// rendering (no scissor to set and restore there).
layout(push_constant) uniform DiscPush {
  layout(offset = 80) vec4 rect;  // u0, v0, u1, v1 of the rectangle (uv in [0, 1], v = 0 at the top row)
} pc;
layout(location = 0) out vec2 uv;
void main() {
  const vec2 corner[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0), vec2(1, 1), vec2(0, 1));
  uv = mix(pc.rect.xy, pc.rect.zw, corner[gl_VertexIndex]);
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
