#version 450
// The projected grid (ocean/ocean_grid_vertex.glsl) for per-pixel shading (ocean_surface.frag): the sea, and the
// underlay under either shading.
#extension GL_GOOGLE_include_directive : require
#include "common/glsl_prelude.glsl"
#include "common/refraction_table.glsl"
#include "common/ocean_brdf.glsl"
#include "common/ocean_sun_image.glsl"
#include "common/ocean_surface.glsl"
#include "ocean/ocean_surface_layout.glsl"
#include "ocean/ocean_grid_vertex.glsl"

layout(location = 0) out vec2 out_sea_offset;  // OceanGridVertex's
layout(location = 1) out vec3 out_view;
layout(location = 2) out vec2 out_geometry;

const ivec2 cell_corners[6] = ivec2[](ivec2(0, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));

// The grid vertex: the index buffer's for the sea; the underlay draws its coarser grid without indices, corner
// i % 6 of cell i / 6 (the same two triangles per cell as the index buffer). Selected, not branched on.
int grid_vertex(int columns) {
  int cell = gl_VertexIndex / 6;
  ivec2 corner = ivec2(cell % (columns - 1), cell / (columns - 1)) + cell_corners[gl_VertexIndex % 6];
  return surface.underlay > 0.5 ? corner.y * columns + corner.x : gl_VertexIndex;
}

void main() {
  OceanGridVertex v = ocean_grid_vertex(grid_vertex(int(surface.grid_size.x)));
  gl_Position = v.position;
  out_sea_offset = v.sea_offset;
  out_view = v.view;
  out_geometry = v.geometry;
}
