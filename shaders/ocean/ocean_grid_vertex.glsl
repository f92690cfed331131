// The projected grid ([Zhang 2015] §3.3.1): a screen-space grid from the sea horizon down, each vertex placed where
// its view ray meets the sea. The ray is followed through the refraction table (status `sea`, elevation at the sea),
// not intersected with a plane, so the sea is curved and refracted like the atmosphere the sun pass sees and meets
// the sky exactly at the table's sea horizon; vertices above it sit on the horizon. Waves shorter than the grid
// cell fade out of the geometry (eq. 3.8) and are left to the normal (eq. 3.10) and the BRDF (eq. 3.11).
// Include after common/* and ocean/ocean_surface_layout.glsl.

const float steepest = 1.5707;  // rad: a ray straight down keeps a finite tangent

struct OceanGridVertex {
  vec4 position;     // clip space
  vec2 sea_offset;   // the undisplaced sea point from the point under the eye (m)
  vec3 view;         // unit vector from the sea point to the eye, in the sea's local frame
  vec2 geometry;     // x: bending of the ray |apparent| - |elevation at sea| (rad); y: distance (m)
  vec2 horizontal;   // unit horizontal direction of the view ray
  float cell_along;  // m: the along-view length of a grid cell on the sea
};

// Grid vertex `vertex` (row-major, surface.grid_size.x columns).
OceanGridVertex ocean_grid_vertex(int vertex) {
  int columns = int(surface.grid_size.x);
  vec2 uv = surface.grid_origin_uv + vec2(vertex % columns, vertex / columns) * surface.grid_step_uv;
  vec3 ray = camera_ray(surface.camera, uv);
  float horizontal_length = length(ray.xy);
  vec2 horizontal = horizontal_length > 1e-6 ? ray.xy / horizontal_length : vec2(0.0, 1.0);
  float apparent = clamp(asin(clamp(ray.z, -1.0, 1.0)), -steepest, surface.sea_horizon);

  // Where the ray meets the sea: the table gives the elevation e there (<= 0); a ray whose elevation goes from
  // `apparent` to e while it descends the observer's height h0 covers d = 2 h0 / (tan|apparent| + tan|e|)
  // (exact for a straight ray, and for a ray of constant curvature relative to the Earth at small angles). At the
  // sea horizon e = 0: the grazing ray, d = the refracted horizon's distance.
  float elevation = max(ocean_sea_elevation(refraction_table, surface_sun(), apparent), -steepest);
  float h0 = surface.observer_height;
  float mean_tangent = max(0.5 * (tan(-apparent) + tan(-elevation)), h0 / 2e6);  // d <= 2000 km (ducts)
  float distance = h0 / mean_tangent;
  vec2 sea_offset = horizontal * distance;
  // Along-view length of a grid cell on the sea, |dd/d(apparent)| x cell angle (d^2 / h0 at small angles).
  float cos_apparent = cos(apparent);
  float cell = h0 * surface.grid_cell_angle / max(mean_tangent * mean_tangent * cos_apparent * cos_apparent, 1e-30);

  vec3 displacement = vec3(0.0);
  int cascades = ocean_cascade_count();
  for (int c = 0; c < cascades; ++c) {
    vec3 coord = vec3(cascade_uv(c, sea_offset), float(2 * c));
    displacement += cascade_weight(c, cell) * textureLod(ocean_field, coord, 0.0).xyz;
  }

  // Drawn on the apparent ray at the sea point's distance: the vertex lands exactly on its pixel, with the waves'
  // displacement added in the local frame.
  // The underlay draw (surface.underlay = 1) places the undisplaced sea just in front of the far value, behind
  // every displaced point: it shows only where the displaced grid left the pixel uncovered.
  vec3 eye = surface.camera.position.xyz;
  vec3 position = eye + vec3(horizontal * distance, distance * tan(apparent)) + displacement * (1.0 - surface.underlay);
  vec3 relative = position - eye;
  vec3 clip = camera_project(surface.camera, relative);
  float depth = surface.depth_projection.x * clip.z + surface.depth_projection.y;  // the host's depth convention

  OceanGridVertex v;
  v.position = vec4(clip.xy, mix(depth, surface.underlay_depth * clip.z, surface.underlay), clip.z);
  v.sea_offset = sea_offset;
  v.view = vec3(-horizontal * cos(elevation), -sin(elevation));
  v.geometry = vec2(elevation - apparent, distance);
  v.horizontal = horizontal;
  v.cell_along = cell;
  return v;
}
