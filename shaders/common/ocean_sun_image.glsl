// The refracted sun as the ocean sees it (shaders only): a lookup in the apparent -> true altitude table
// (common/refraction_table.glsl, the same table as the sun pass) and the sun's image row by row. The glitter
// integrates the surface's slope distribution over these rows, so its shape and colour follow the mirage and it
// vanishes with the sun's image. Swap ocean_sun_image_row() for the sun module's function to share one model.
// Include common/glsl_prelude.glsl, common/refraction_table.glsl and common/ocean_brdf.glsl first.

struct OceanSunImage {
  RefractionAxis axis;
  int row;                // table row (wavelength band) that shapes the image
  vec4 bennett;           // above the switch: pressure (hPa), temperature (degC), refraction scale, air-mass scale
  real observer_height;   // m, the table's observer
  real true_altitude;     // rad, the sun's centre
  real angular_radius;    // rad
  vec3 radiance;          // disc radiance after extinction at reference_air_mass (linear RGB, sky units)
  real reference_air_mass;
  vec3 optical_depth;     // per unit relative air mass
};

// The table's sample (true altitude, status, air mass, minimum height) at an apparent altitude.
vec4 ocean_refraction_sample(sampler2D table, IN(OceanSunImage) sun, real apparent) {
  return refraction_lookup(table, sun.axis, sun.row, sun.bennett, sun.observer_height, apparent);
}

// The row of the sun's image at apparent altitude `apparent`, for a sun whose true centre is at `sun_altitude`
// (the observer's, or a shifted frame's): false when that ray does not reach the disc; else the half-width of the
// row in azimuth (rad), its half-chord in disc radii (for ocean_row_limb_darkening) and its disc-centre radiance
// (extinguished along the refracted ray's own air mass).
bool ocean_sun_image_row(sampler2D table, IN(OceanSunImage) sun, real apparent, real sun_altitude,
                         OUT(real) half_width, OUT(real) chord, OUT(vec3) radiance) {
  vec4 s = ocean_refraction_sample(table, sun, apparent);
  half_width = 0.0;
  chord = 0.0;
  radiance = vec3(0.0);
  if (s.y != REFRACTION_ESCAPED) return false;
  half_width = ocean_disc_row_half_width(s.x, sun_altitude, sun.angular_radius);
  if (half_width <= 0.0) return false;
  chord = half_width * cos(s.x) / sun.angular_radius;
  radiance = sun.radiance * exp(-sun.optical_depth * (s.z - sun.reference_air_mass));
  return true;
}

// Elevation (rad, <= 0) at which the view ray of apparent altitude `apparent` meets the sea; 0 (grazing) for rays
// at or above the sea horizon. The table starts just below the sea horizon; steeper rays follow Bouguer's
// invariant n r cos(e) = constant, calibrated on the table's first sample: cos(e) = k cos(apparent).
real ocean_sea_elevation(sampler2D table, IN(OceanSunImage) sun, real apparent) {
  if (apparent < sun.axis.start.x) {
    vec4 first = texelFetch(table, ivec2(0, sun.row), 0);
    real k = cos(first.x) / cos(sun.axis.start.x);
    return -acos(min(k * cos(apparent), 1.0));
  }
  vec4 s = ocean_refraction_sample(table, sun, apparent);
  return s.y == REFRACTION_SEA ? min(s.x, 0.0) : 0.0;
}
