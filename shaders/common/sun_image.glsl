// The refracted, extinguished image of the sun's disc seen along a view direction ([Zhang 2015] §3.2.2:
// "in fragment shader, check if each ray hits the sun"). Shared subset (docs/design.md §11): the per-band formula below
// is compiled as C++ by the CPU reference (modules/sun/src/sun_reference.cpp); the texture-reading part at the end
// is GLSL only. Requires hosek_wilkie.glsl, hosek_wilkie_sun.glsl and refraction_table.glsl first.
//
// Per band b (one row of the refraction table):
//   L_b = K_b * exp(-tau_b * m) * limb_b(mu)                         (Beer-Lambert along the bent ray)
// m: the table's relative optical air mass of the ray; tau_b: zenith optical depth of the Hosek-Wilkie 2013 solar
// model itself (fitted between 90 and 10 deg true elevation with Kasten & Young's air mass; Beer-Lambert then
// reproduces the model within 1.5% over 90..10 deg), K_b = L_HW,b(90 deg) * exp(tau_b), limb_b: the model's limb
// darkening normalised to 1 at the centre.
// The band's image adds K_b * rgb_b * ... to linear sRGB: rgb_b are the CIE 1931 weights of the band
// (modules/sun/src/sun_bands.cpp), folded into rgb_weight together with K_b.
#ifndef MORGANA_SUN_IMAGE_GLSL
#define MORGANA_SUN_IMAGE_GLSL

const int SUN_MAX_BANDS = 24;

// The sun's true position and angular size (rad).
struct SunDisc {
  real true_altitude;
  real azimuth;
  real angular_radius;
};

struct SunBandGpu {
  vec3 rgb_weight;       // K_b * linear-sRGB weight of the band
  real optical_depth;    // tau_b
  vec3 limb012;          // limb darkening c0..c2 (normalised: sum c_i = 1)
  real table_row;        // the band's row of the refraction table
  vec3 limb345;          // c3..c5
  real bennett_scale;    // refraction scale above the Bennett switch (the table's)
  real air_mass_scale;   // air-mass scale above the switch
};

// Angle between two directions given as (altitude, azimuth): the haversine form, accurate for the small angles of
// the solar disc in float (acos of a dot product loses them: 1 - cos 0.255 deg = 1e-5).
real sun_angular_distance(real altitude_a, real azimuth_a, real altitude_b, real azimuth_b) {
  real s_alt = sin(0.5 * (altitude_a - altitude_b));
  real s_az = sin(0.5 * (azimuth_a - azimuth_b));  // period 2 pi in the azimuth difference: no wrapping needed
  real h = s_alt * s_alt + cos(altitude_a) * cos(altitude_b) * s_az * s_az;
  return 2.0 * asin(sqrt(clamp(h, 0.0, 1.0)));
}

// A band stands for the wavelengths of its hat, from its lower to its upper neighbour in the spectrum (sun_bands.cpp's
// linear weights), over which a ray's true altitude moves with the dispersion: by half the difference of the
// neighbours' true altitudes either side of the band's own (the one neighbour's difference at the spectrum's
// ends). Samples `lower`, `ray`, `upper` of one ray in the neighbouring bands; a neighbour whose ray did not escape
// (or a missing one: pass a sea sample) does not count. Without it each band's image would end in a hard edge and
// a disc whose bands image apart (the green flash's nested lenses) would show one ring per band instead of the
// blend of the wavelengths the bands stand for.
real sun_band_spread(IN(vec4) lower, IN(vec4) ray, IN(vec4) upper) {
  bool has_lower = lower.y == REFRACTION_ESCAPED, has_upper = upper.y == REFRACTION_ESCAPED;
  if (has_lower && has_upper) return 0.5 * abs(upper.x - lower.x);
  if (has_lower) return abs(ray.x - lower.x);
  if (has_upper) return abs(upper.x - ray.x);
  return 0.0;
}

// The integral from -inf to t of the cumulative triangular distribution of half-width s >= 0 about 0 (the hat's
// weights over an edge's positions); t itself past s, max(t, 0) for s = 0. It differs from max(t, 0) by at most
// s / 6: below 1e-12 rad (whose square float still holds, flushing no denominator to 0) that is taken.
real sun_edge_integral(real t, real s) {
  if (s < 1e-12) return max(t, 0.0);
  if (t >= s) return t;
  if (t <= -s) return 0.0;
  if (t <= 0.0) return (t + s) * (t + s) * (t + s) / (6.0 * s * s);
  return s / 6.0 + t - (s * s * s - (s - t) * (s - t) * (s - t)) / (6.0 * s * s);
}

// Linear sRGB radiance that band `band` adds for a ray whose table sample is `ray` (true altitude, status, air
// mass, minimum height) seen at azimuth `view_azimuth`.
// Only escaped rays can see the sun: sea and trapped rays give nothing. The disc's edge is covered as a box pixel
// (`pixel_angle`, rad, > 0) of true angle covers a straight edge whose position the band's wavelengths spread
// triangularly over +-spread (sun_band_spread) times the edge's slope in altitude: the box's mean of
// the triangle's cumulative distribution; a plain ramp over the pixel where the spread is 0.
vec3 sun_band_radiance(IN(SunBandGpu) band, IN(vec4) ray, real view_azimuth, IN(SunDisc) sun, real pixel_angle,
                       real spread) {
  if (ray.y != REFRACTION_ESCAPED) return vec3(0.0);
  real gamma = sun_angular_distance(ray.x, view_azimuth, sun.true_altitude, sun.azimuth);
  real inside = sun.angular_radius - gamma;
  real edge_spread = spread * min(abs(ray.x - sun.true_altitude) / max(gamma, 1e-9), 1.0);
  real coverage = clamp((sun_edge_integral(inside + 0.5 * pixel_angle, edge_spread) -
                         sun_edge_integral(inside - 0.5 * pixel_angle, edge_spread)) / pixel_angle, 0.0, 1.0);
  if (coverage <= 0.0) return vec3(0.0);
  real mu = solar_disc_mu(min(gamma, sun.angular_radius), sun.angular_radius);
  real limb = solar_limb_darkening(band.limb012, band.limb345, mu);
  real radiance = coverage * limb * exp(-band.optical_depth * ray.z);
  return band.rgb_weight * radiance;
}

#ifdef MORGANA_GLSL_PRELUDE
// What the host uploads (std430; host mirror: modules/sun/src/gpu_layout.hpp).
struct SunTableGpu {
  vec4 axis_start;        // RefractionAxis of the table texture (refraction_table.glsl)
  vec4 axis_step;
  vec4 axis_first_texel;
  float axis_end;         // rad
  float axis_last_texel;
  float observer_pressure_hpa;
  float observer_temperature_c;
  float observer_height_m;
  float band_count;
  SunBandGpu bands[SUN_MAX_BANDS];  // at offset 80
};

// A shader that wants the sun's image defines SUN_TABLE_BUFFER_BINDING and SUN_TABLE_TEXTURE_BINDING (set 0),
// binds the sun pass's band block (sun/gpu_layout.hpp) and the table (atmosphere::RefractionTableGpu) there, and
// calls sun_image_radiance(). A storage buffer, not a
// uniform block: lavapipe inlines uniforms that bound loops (the band count) and re-optimises the shader at every
// draw (measured: ~2 ms per draw at any size).
#if defined(SUN_TABLE_BUFFER_BINDING) && defined(SUN_TABLE_TEXTURE_BINDING)
layout(std430, set = 0, binding = SUN_TABLE_BUFFER_BINDING) readonly buffer SunTableBlock { SunTableGpu sun_table; };
layout(set = 0, binding = SUN_TABLE_TEXTURE_BINDING) uniform sampler2D sun_refraction_table;

// The table's sample for band slot i (refraction_table.glsl's lookup).
vec4 sun_refraction_sample(int i, float apparent) {
  RefractionAxis axis = RefractionAxis(sun_table.axis_start, sun_table.axis_step, sun_table.axis_first_texel,
                                       sun_table.axis_end, sun_table.axis_last_texel);
  vec4 bennett = vec4(sun_table.observer_pressure_hpa, sun_table.observer_temperature_c,
                      sun_table.bands[i].bennett_scale, sun_table.bands[i].air_mass_scale);
  return refraction_lookup(sun_refraction_table, axis, int(sun_table.bands[i].table_row), bennett,
                           sun_table.observer_height_m, apparent);
}

// Linear sRGB radiance of the sun's refracted images along a world direction (unit, +z up; at the observer).
// Every image (multiple images, inverted slices, the omega foot, the green rim) comes out of the per-band lookup.
vec3 sun_image_radiance(vec3 direction, SunDisc sun, float pixel_angle) {
  float apparent = asin(clamp(direction.z, -1.0, 1.0));
  float azimuth = (direction.x == 0.0 && direction.y == 0.0) ? 0.0 : atan(direction.x, direction.y);
  vec3 rgb = vec3(0.0);
  int bands = int(sun_table.band_count);  // in increasing wavelength (sun_bands)
  const vec4 none = vec4(0.0, REFRACTION_SEA, 0.0, 0.0);
  vec4 lower = none, ray = sun_refraction_sample(0, apparent);
  for (int i = 0; i < bands; ++i) {
    vec4 upper = i + 1 < bands ? sun_refraction_sample(i + 1, apparent) : none;
    rgb += sun_band_radiance(sun_table.bands[i], ray, azimuth, sun, pixel_angle, sun_band_spread(lower, ray, upper));
    lower = ray;
    ray = upper;
  }
  // A lone band's colour (the green rim) lies outside the sRGB gamut (negative red): clip to it, so downstream
  // passes (logarithmic exposure metering) only ever see radiance >= 0.
  return max(rgb, vec3(0.0));
}
#endif
#endif

#endif
