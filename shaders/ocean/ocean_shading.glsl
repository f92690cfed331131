// The sea's light ([Zhang 2015] §3.3.2, eqs. 3.10-3.18): the normal from the cascades that the footprint resolves, the
// slope variance of everything it does not (along / across the wind from the world footprint J J^T), then
// reflected sky (mean Fresnel, eq. 3.16; sky texture in the reflected direction, eq. 3.17), light from the water
// body (eq. 3.18), the sun's glitter integrated over the refracted sun's image (eq. 3.14 per image row, with the
// row's mean limb darkening) and whitecaps. Evaluated per pixel (ocean_surface.frag, footprint from screen
// derivatives) or per grid vertex (ocean_surface_gouraud.*, footprint of the grid cell: the waves between pixel and
// cell go into the variance).
// Include after common/* and ocean/ocean_surface_layout.glsl.

const int sun_taps = 4;  // rows of the sun's image per pixel (only where the slope lobe reaches the image)
layout(constant_id = 0) const int sky_taps = 4;  // SurfaceFrame::sky_taps, the pipeline's specialization constant
// Whether the slope lobe reaches the sun's image: the facet slope is differenced over sun_lobe_step (rad) of sun
// altitude and scaled to half the image's altitude span, i.e. by 0.5 / sun_lobe_step (written out: the float
// quotient would round differently).
const float sun_lobe_step = 1e-3;
const float sun_lobe_half_span_per_step = 500.0;  // 0.5 / sun_lobe_step
// Squared Mahalanobis distance past which the slope Gaussian exp(-m/2) is below e^-20 ~ 2e-9 of its peak: the
// glitter's peak is under 1e4 times the sky's radiance at any allowed view (sun over sky < 1e5 at a low sun, slope
// density < 2e3 at the variance floor, over the disc's 6.8e-5 sr), so what is cut is < 2e-5 of the sky, far under a
// display's code value. (Each unit of m costs glitter taps over a wider band of the sea.)
const float sun_lobe_cutoff = 40.0;

// Aerial perspective (common/aerial_perspective.glsl) over the straight ray from the eye down to the sea point
// `distance` away in the horizontal direction `horizontal`: the air dims the sea and adds the light it scatters,
// which for a downward ray (T(inf) = 0) tends to the horizon's sky, so the far sea fades into the sky above it.
vec3 ocean_haze(vec3 radiance, float distance, vec2 horizontal) {
  float h0 = surface.observer_height;
  float sin_elevation = -h0 / max(distance, h0);
  float rayleigh = haze_equivalent_length(h0, sin_elevation, distance, surface.haze_rayleigh.w);
  float aerosol = haze_equivalent_length(h0, sin_elevation, distance, surface.haze_aerosol.w);
  vec3 transmittance = exp(-(surface.haze_rayleigh.xyz * rayleigh + surface.haze_aerosol.xyz * aerosol));
  vec3 horizon = sample_sky(sky_texture, vec3(horizontal, 0.0), surface.sun_direction);
  return radiance * transmittance + horizon * (1.0 - transmittance);
}

// sea_dx, sea_dy: world-space derivatives of the sea point across the footprint (the columns of J). Returns the
// radiance (rgb) and the whitecap coverage over the footprint (a, 0..1: the foam AOV).
vec4 ocean_shade(vec2 sea_offset, vec3 view_in, vec2 geometry, vec2 sea_dx, vec2 sea_dy) {
  vec3 v = normalize(view_in);
  vec2 wind_along = surface.downwind, wind_across = vec2(-surface.downwind.y, surface.downwind.x);
  float footprint_along = ocean_footprint_length(sea_dx, sea_dy, wind_along);
  float footprint_across = ocean_footprint_length(sea_dx, sea_dy, wind_across);

  vec2 slope_wind = vec2(0.0), choppy = vec2(0.0);
  float choppy_xy = 0.0;
  vec2 sigma_sq = surface.unresolved_slope_variance;
  float filtered_sq = 0.0;  // the resolved waves' variance this footprint filters out
  int cascades = ocean_cascade_count();
  for (int c = 0; c < cascades; ++c) {
    float w_along = cascade_weight(c, footprint_along), w_across = cascade_weight(c, footprint_across);
    vec2 uv = cascade_uv(c, sea_offset);
    vec4 s = textureLod(ocean_field, vec3(uv, float(2 * c + 1)), 0.0);
    slope_wind += vec2(w_along * dot(s.xy, wind_along), w_across * dot(s.xy, wind_across));
    float w = sqrt(w_along * w_across);
    choppy += w * s.zw;
    choppy_xy += w * textureLod(ocean_field, vec3(uv, float(2 * c)), 0.0).w;
    vec2 filtered = vec2(ocean_filtered_variance(surface.resolved_along[c], w_along),
                         ocean_filtered_variance(surface.resolved_across[c], w_across));
    sigma_sq += filtered;
    filtered_sq += filtered.x + filtered.y;
  }
  // Whitecaps where the choppy map of the resolved waves folds (Jacobian below the threshold, whitecaps.hpp) over
  // this footprint; the Jacobian's spread from the resolved waves filtered out here: its derivative terms have
  // about choppiness^2 x their slope variance (Dupuy & Bruneton 2012 treat the unresolved Jacobian as Gaussian).
  // The short waves of the BRDF's remainder ride on the breaking crests, they do not make them.
  float jacobian_sigma = surface.choppiness * sqrt(filtered_sq);
  float foam = ocean_foam_coverage(ocean_jacobian(vec4(0.0, 0.0, 0.0, choppy_xy), vec4(0.0, 0.0, choppy)),
                                   surface.foam_jacobian, jacobian_sigma);
  sigma_sq = max(sigma_sq, vec2(surface.variance_floor));
  vec2 slope_world = slope_wind.x * wind_along + slope_wind.y * wind_across;
  vec3 n = normalize(ocean_surface_normal(vec4(0.0), vec4(slope_world, choppy)));
  vec3 t_along = normalize(vec3(wind_along, 0.0) - n * dot(n, vec3(wind_along, 0.0)));
  mat3 to_tangent = transpose(mat3(t_along, cross(n, t_along), n));
  vec3 v_t = to_tangent * v;
  v_t = normalize(vec3(v_t.xy, max(v_t.z, 1e-4)));  // a resolved facet turned away: seen at grazing

  // Sky (eqs. 3.15-3.17): the reflected ray leaves the sea `bending` below the apparent altitude it reaches the
  // observer's height at (the view ray's path mirrored), so the sky is read at its elevation plus the bending.
  // The sky is read across the slope lobe (ocean_sky_tap, sky_taps lookups per shading point). No facet facing the
  // eye within 3 sigma (a resolved facet turned away): the horizon.
  // The bending turns each reflected ray up in its vertical plane: (cos e, sin e) -> (cos(e + b), sin(e + b)).
  float bending = geometry.x, cos_bending = cos(bending), sin_bending = sin(bending);
  mat3 to_world = transpose(to_tangent);
  vec3 sky_sum = vec3(0.0);
  float sky_weight = 0.0;
  for (int k = 0; k < sky_taps; ++k) {
    vec3 r_t;
    float weight;
    ocean_sky_tap(k, sky_taps, v_t, sigma_sq, r_t, weight);
    vec3 r = to_world * r_t;
    float r_horizontal = length(r.xy);
    vec2 r_azimuth = r_horizontal > 1e-6 ? r.xy / r_horizontal : vec2(0.0, 1.0);
    vec3 sky_direction = vec3(r_azimuth * (r_horizontal * cos_bending - r.z * sin_bending),
                              r.z * cos_bending + r_horizontal * sin_bending);
    sky_sum += weight * sample_sky(sky_texture, sky_direction, surface.sun_direction);
    sky_weight += weight;
  }
  float sigma_view = sqrt(ocean_variance_along(v_t, sigma_sq));
  float mean_fresnel = ocean_mean_fresnel(v_t.z, sigma_view);
  vec3 sky = mean_fresnel * (sky_weight > 0.0 ? sky_sum / sky_weight : sample_sky(sky_texture, vec3(-v.xy, 0.0),
                                                                                     surface.sun_direction));
  vec3 water = (1.0 - mean_fresnel) * surface.sea_colour * surface.sky_irradiance / OCEAN_PI;

  // Sun (eq. 3.14 integrated over the refracted sun's image, row by row through the refraction table). The
  // reflected ray reaches the observer's height about 2 d further on, where the sun stands 2 d / R higher.
  // No branch on the uniform "any image" flag: lavapipe re-optimises a shader at every draw for each uniform that
  // decides a branch or a loop (measured: ~5 ms a frame here); the flag zeroes the tap count instead.
  vec3 limb[6];
  for (int i = 0; i < 6; ++i) limb[i] = surface.sun_limb_darkening[i].xyz;
  vec3 sun;
  {
    float sun_horizontal_length = length(surface.sun_direction.xy);
    vec2 sun_horizontal = sun_horizontal_length > 1e-6 ? surface.sun_direction.xy / sun_horizontal_length
                                                       : vec2(0.0, 1.0);
    vec2 view_horizontal = length(v.xy) > 1e-6 ? -normalize(v.xy) : sun_horizontal;
    float shift = 2.0 * geometry.y / surface.earth_radius * dot(sun_horizontal, view_horizontal);
    float sun_altitude = surface.sun_true_altitude + shift;
    float lowest = surface.sun_image_altitudes.x + shift, highest = surface.sun_image_altitudes.y + shift;
    vec3 l, along_row;
    float centre = 0.5 * (lowest + highest);
    ocean_row_direction(centre - bending, sun_horizontal, to_tangent, l, along_row);
    // Does the slope lobe reach the image? Its extent in slope space widens the Gaussian for this test.
    vec3 l_up, unused;
    ocean_row_direction(centre - bending + sun_lobe_step, sun_horizontal, to_tangent, l_up, unused);
    vec2 slope_centre = ocean_facet_slope(v_t, l);
    vec2 extent = abs(ocean_facet_slope(v_t, l_up) - slope_centre) * (sun_lobe_half_span_per_step * (highest - lowest))
                + abs(ocean_facet_slope_rate(v_t, l, along_row)) * surface.sun_angular_radius;
    vec2 reach_sq = sigma_sq + extent * extent;
    float mahalanobis = slope_centre.x * slope_centre.x / reach_sq.x + slope_centre.y * slope_centre.y / reach_sq.y;
    int taps = sun_taps * int(surface.sun_image_visible > 0.5) * int(mahalanobis < sun_lobe_cutoff) * int(l.z > 0.0);
    vec3 rows = vec3(0.0);
    for (int k = 0; k < taps; ++k) {
      float apparent, weight, half_width, chord;
      vec3 radiance, lk, dk;
      ocean_image_tap(k, sun_taps, lowest, highest, apparent, weight);
      if (!ocean_sun_image_row(refraction_table, surface_sun(), apparent, sun_altitude, half_width, chord, radiance))
        continue;
      ocean_row_direction(apparent - bending, sun_horizontal, to_tangent, lk, dk);
      vec3 darkening = ocean_row_limb_darkening(limb, ocean_facet_slope(v_t, lk), ocean_facet_slope_rate(v_t, lk, dk),
                                                sigma_sq, half_width, chord);
      rows += radiance * darkening * (weight * ocean_sun_row(v_t, lk, dk, sigma_sq, half_width));
    }
    sun = taps > 0 ? ocean_sun_factor(v_t, l, sigma_sq) * rows : vec3(0.0);  // no image: nothing, never 0 x inf
  }

  // Whitecaps: a diffuse white lit by the sky and the sun.
  vec3 irradiance = ocean_level_irradiance(surface.sky_irradiance,
                                           surface.sun_radiance * ocean_disc_limb_darkening(limb),
                                           surface.sun_angular_radius, surface.sun_direction.z);
  vec3 whitecap = surface.foam_albedo * irradiance / OCEAN_PI;
  float coverage = clamp(foam, 0.0, 1.0);
  vec3 seen = ocean_haze(mix(sky + water + sun, whitecap, coverage), geometry.y, -normalize(v.xy));
  // Pre-exposed so nothing clips; the target is RGBA16F: a reflection brighter still is held at
  // its largest finite value rather than infinity.
  return vec4(min(seen * surface.pre_exposure, vec3(65504.0)), coverage);
}
