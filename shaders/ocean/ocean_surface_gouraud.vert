#version 450
// The projected grid shaded per vertex (SurfaceFrame::per_pixel_shading = false): the vertices
// ocean_grid_lighting.comp placed and shaded, ~25x fewer shading evaluations than pixels at 6 px cells, what a CPU
// rasteriser (lavapipe) can afford.
#extension GL_GOOGLE_include_directive : require
#include "ocean/ocean_lit_vertex.glsl"

layout(std430, set = 0, binding = 0) readonly buffer LitGrid { OceanLitVertex lit[]; };
layout(location = 0) out vec4 out_radiance_foam;

void main() {
  OceanLitVertex v = lit[gl_VertexIndex];
  gl_Position = v.position;
  out_radiance_foam = v.radiance_foam;
}
