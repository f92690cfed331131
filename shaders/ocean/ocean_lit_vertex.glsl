// A grid vertex placed and shaded by ocean_grid_lighting.comp; host mirror: kLitVertexBytes
// (modules/ocean/src/ocean_surface_pass.cpp).
struct OceanLitVertex {
  vec4 position;         // clip space
  vec4 radiance_foam;    // ocean_shade's radiance and whitecap coverage
};
