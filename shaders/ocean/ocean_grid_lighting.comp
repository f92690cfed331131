#version 450
// Pass "ocean grid lighting" (per-vertex shading): places and shades each vertex of the projected grid once
// (ocean/ocean_grid_vertex.glsl, ocean/ocean_shading.glsl over the grid cell's footprint: along the view and
// across it), for ocean_surface_gouraud.vert to draw. A compute pass because lavapipe runs vertex shaders on one
// thread, and once per use of a vertex its cache misses; compute runs on every core, each vertex once.
#extension GL_GOOGLE_include_directive : require
#include "common/glsl_prelude.glsl"
#include "common/refraction_table.glsl"
#include "common/hosek_wilkie.glsl"
#include "common/sky_texture.glsl"
#include "common/aerial_perspective.glsl"
#include "common/ocean_brdf.glsl"
#include "common/ocean_sun_image.glsl"
#include "common/ocean_surface.glsl"
#include "ocean/ocean_surface_layout.glsl"
#include "ocean/ocean_grid_vertex.glsl"
#include "ocean/ocean_shading.glsl"
#include "ocean/ocean_lit_vertex.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 4) writeonly buffer LitGrid { OceanLitVertex lit[]; };

void main() {
  int vertex = int(gl_GlobalInvocationID.x);
  if (vertex >= int(surface.grid_size.x * surface.grid_size.y)) return;
  OceanGridVertex v = ocean_grid_vertex(vertex);
  vec2 across = vec2(v.horizontal.y, -v.horizontal.x) * v.geometry.y * surface.grid_cell_angle;
  lit[vertex] = OceanLitVertex(v.position, ocean_shade(v.sea_offset, v.view, v.geometry, v.horizontal * v.cell_along,
                                                       across));
}
