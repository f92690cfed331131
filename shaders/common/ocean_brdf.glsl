// The sea surface's light ([Zhang 2015] §3.3, eqs. 3.8-3.18; [Bruneton 2010]), written once in
// the shared subset (docs/design.md §11) so the CPU tests run the very formulas the fragment shader runs.
// Slopes live in the tangent frame of the filtered normal: axis u along the wind, axis c across it, n up; a
// direction in that frame is (u, c, n). Slope variances (sigma_sq) are (along wind, across wind).
//
// Fixed here against the Bruneton 2010 reference code (docs/design.md §9.5):
//  - erfc is accurate (Numerical Recipes' Chebyshev fit, fractional error < 1.2e-7), not the fast fit that is
//    1.4-5x too large at 80-85 degrees of zenith;
//  - the slope variance along the view azimuth uses cos^2 of that azimuth from the vector's components, not
//    1/(1 + phi^2) of the angle phi;
//  - the pixel footprint is the world-space J J^T (ocean_footprint_length), not J^T J;
//  - no lookup table, so no clamp at large footprints: the filter weights fall to 0 and every filtered slope
//    goes into the BRDF variance.

const real OCEAN_PI = 3.14159265358979323846;
const real OCEAN_FRESNEL_R0 = 0.02;  // normal-incidence reflectance of sea water (Bruneton 2010)
const real OCEAN_FILTER_N_MIN = 1.0; // eq. 3.8: fade waves between 1 and 2.5 cells per wavelength ([Zhang 2015] §3.3.1)
const real OCEAN_FILTER_N_MAX = 2.5;

// e^(x^2) erfc(x) for x >= 0 (the scaled complementary error function): Numerical Recipes' erfcc without its
// exp(-x^2) factor, so large arguments neither underflow nor cancel.
real ocean_erfcx_positive(real x) {
  real t = 1.0 / (1.0 + 0.5 * x);
  real p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 + t * (-0.18628806 + t * (0.27886807
         + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277))))))));
  return t * exp(p);
}

// erfc(x) for any x, fractional error < 1.2e-7.
real ocean_erfc(real x) {
  real z = abs(x);
  real value = ocean_erfcx_positive(z) * exp(-z * z);
  return x >= 0.0 ? value : 2.0 - value;
}

// erf(b) - erf(a) without cancelling two numbers near +-1 (the Gaussian's tails).
real ocean_erf_difference(real a, real b) {
  if (a >= 0.0) return ocean_erfc(a) - ocean_erfc(b);
  if (b <= 0.0) return ocean_erfc(-b) - ocean_erfc(-a);
  return 2.0 - ocean_erfc(b) - ocean_erfc(-a);
}

// Smith's shadowing term for Gaussian slopes, Lambda(nu) = (exp(-nu^2) / (nu sqrt(pi)) - erfc(nu)) / 2 with
// nu = cot(theta) / sqrt(2 sigma_dir^2), written with the scaled erfc so it neither cancels nor divides 0 by 0.
// `direction` is a unit vector in the tangent frame. sin^2(theta) sigma_dir^2 = d_u^2 sigma_u^2 + d_c^2 sigma_c^2
// is the variance along the direction's azimuth: cos^2 of the azimuth comes from the components (the fix).
real ocean_smith_lambda(IN(vec3) direction, IN(vec2) sigma_sq) {
  real spread = 2.0 * (direction.x * direction.x * sigma_sq.x + direction.y * direction.y * sigma_sq.y);
  real nu = max(direction.z, 0.0) / sqrt(max(spread, 1e-30));
  if (nu > 9.0) return 0.0;  // exp(-81) / (2 nu sqrt(pi)) < 1e-36: no shadowing left
  nu = max(nu, 1e-6);        // a grazing direction: Lambda ~ 1/(2 nu sqrt(pi)), finite in the products below
  return max(exp(-nu * nu) / (2.0 * nu * sqrt(OCEAN_PI)) * (1.0 - nu * sqrt(OCEAN_PI) * ocean_erfcx_positive(nu)), 0.0);
}

// Slope variance along the azimuth of a direction (tangent frame), for the mean Fresnel fit (eq. 3.16).
real ocean_variance_along(IN(vec3) direction, IN(vec2) sigma_sq) {
  real horizontal = direction.x * direction.x + direction.y * direction.y;
  if (horizontal <= 0.0) return 0.5 * (sigma_sq.x + sigma_sq.y);  // straight down: every azimuth alike
  return (direction.x * direction.x * sigma_sq.x + direction.y * direction.y * sigma_sq.y) / horizontal;
}

// Gaussian slope distribution p(zeta) (Ross, Dion & Potvin 2005).
real ocean_slope_pdf(IN(vec2) slope, IN(vec2) sigma_sq) {
  return exp(-0.5 * (slope.x * slope.x / sigma_sq.x + slope.y * slope.y / sigma_sq.y))
       / (2.0 * OCEAN_PI * sqrt(sigma_sq.x * sigma_sq.y));
}

real ocean_schlick_fresnel(real cos_angle) {
  real m = 1.0 - clamp(cos_angle, 0.0, 1.0);
  return OCEAN_FRESNEL_R0 + (1.0 - OCEAN_FRESNEL_R0) * m * m * m * m * m;
}

// The Fresnel-shadowing factor of eq. 3.14 without the slope density: F(v.h) / (4 h_n^4 v_n (1 + L(v) + L(l))),
// for unit v (towards the eye) and l (towards the light) in the tangent frame. 0 below the surface.
real ocean_sun_factor(IN(vec3) v, IN(vec3) l, IN(vec2) sigma_sq) {
  if (v.z <= 0.0 || l.z <= 0.0) return 0.0;
  vec3 h = normalize(v + l);
  real hz2 = h.z * h.z;
  return ocean_schlick_fresnel(dot(v, h))
       / (4.0 * hz2 * hz2 * v.z * (1.0 + ocean_smith_lambda(v, sigma_sq) + ocean_smith_lambda(l, sigma_sq)));
}

// Slope zeta_h of the facet that mirrors l into v: h = v + l (unnormalised: the ratio does not need it).
vec2 ocean_facet_slope(IN(vec3) v, IN(vec3) l) {
  vec3 h = v + l;
  return vec2(-h.x / h.z, -h.y / h.z);
}

// Eq. 3.14 per unit sun radiance x solid angle: reflected radiance = L_sun Omega_sun * ocean_sun_reflectance.
// (Also f_r(v, l) cos(theta_l): its integral over l is the directional albedo, <= 1.)
real ocean_sun_reflectance(IN(vec3) v, IN(vec3) l, IN(vec2) sigma_sq) {
  real factor = ocean_sun_factor(v, l, sigma_sq);
  if (factor <= 0.0) return 0.0;
  return factor * ocean_slope_pdf(ocean_facet_slope(v, l), sigma_sq);
}

// Mean Fresnel reflectance over the visible slopes, Bruneton's fit (eq. 3.16); sigma_view = slope standard
// deviation along the view azimuth.
real ocean_mean_fresnel(real cos_view, real sigma_view) {
  return OCEAN_FRESNEL_R0 + (1.0 - OCEAN_FRESNEL_R0) * pow(1.0 - clamp(cos_view, 0.0, 1.0), 5.0 * exp(-2.69 * sigma_view))
       / (1.0 + 22.7 * pow(sigma_view, 1.5));
}

// Eq. 3.8: w(a, b, x) = 3 x'^2 - 2 x'^3, x' = clamp((x - a) / (b - a), 0, 1), x = wavelength / cell size: 0 for
// waves shorter than N_min cells, 1 above N_max.
real ocean_filter_weight(real wavelength, real cell) {
  return smoothstep(OCEAN_FILTER_N_MIN, OCEAN_FILTER_N_MAX, wavelength / max(cell, 1e-30));
}

// Length of a pixel's world footprint along the unit horizontal direction `direction`: sqrt(d^T J J^T d), J's
// columns being the world-space derivatives of the sea point along screen x and y. J J^T is the footprint's
// covariance in the world (J^T J, its screen-space twin, is wrong as soon as the camera is yawed).
real ocean_footprint_length(IN(vec2) d_dx, IN(vec2) d_dy, IN(vec2) direction) {
  real a = dot(direction, d_dx);
  real b = dot(direction, d_dy);
  return sqrt(a * a + b * b);
}

// Eq. 3.11 for one band of waves whose normal weight is w_n: the variance its filtered part adds to the BRDF,
// (1 - w_n)^2 times its slope variance (the small-slope form of 1 - sqrt(1 - k^2 w_r^2 h^2)).
real ocean_filtered_variance(real resolved_variance, real normal_weight) {
  real w_r = 1.0 - normal_weight;
  return w_r * w_r * resolved_variance;
}

// The reflected sky over the slope lobe (eq. 3.17 without its one mirror direction): a facet of slope zeta about
// the resolved normal (tangent frame: z along it) has the normal direction m = (-zeta, 1), is seen in proportion
// to its projected area max(v . m, 0) = v_z - |v_xy| u (u: the slope along the view's horizontal direction, the
// one that moves the mirrored ray up and down the sky) and mirrors v into r. Tap k of `count`: the midpoint rule
// in u over the visible facets within 3 sigma (u < v_z / |v_xy|), weighted by the Gaussian and the projected
// area, at the mean slope across given u. The caller divides by the weights' sum (0: no facet within 3 sigma faces
// the eye). count 1: the mirror direction alone, weight 1. A facet mirroring below the horizon sees the horizon
// (the sea beyond it, at grazing, reflects the sky there almost wholly).
void ocean_sky_tap(int k, int count, IN(vec3) v, IN(vec2) sigma_sq, OUT(vec3) r, OUT(real) weight) {
  real v_horizontal = length(vec2(v.x, v.y));
  vec2 h = v_horizontal > 1e-6 ? vec2(v.x, v.y) / v_horizontal : vec2(1.0, 0.0), a = vec2(-h.y, h.x);
  real s_hh = h.x * h.x * sigma_sq.x + h.y * h.y * sigma_sq.y;
  real s_ha = h.x * a.x * sigma_sq.x + h.y * a.y * sigma_sq.y;
  real u_lo = -3.0 * sqrt(s_hh), u_hi = min(3.0 * sqrt(s_hh), v.z / max(v_horizontal, 1e-6));
  real u = count == 1 ? 0.0 : u_lo + (real(k) + 0.5) * (u_hi - u_lo) / real(count);
  vec2 zeta = u * h + (u * s_ha / s_hh) * a;
  vec3 m = vec3(-zeta, 1.0);
  r = reflect(-v, m / length(m));
  r = vec3(r.x, r.y, max(r.z, 0.0));
  r = length(r) > 1e-6 ? r / length(r) : vec3(0.0, 0.0, 1.0);  // straight down: any horizon, none is nearer
  weight = count == 1 ? 1.0
         : u_hi > u_lo ? exp(-0.5 * u * u / s_hh) * max(dot(v, m), 0.0)
         : 0.0;
}

// The light on a level surface: the sky's irradiance plus the sun's disc (its mean radiance over the solid angle
// pi r^2, at its true sine of elevation). What whitecaps are lit by, and the white the `daylight` white balance
// shows neutral.
vec3 ocean_level_irradiance(IN(vec3) sky_irradiance, IN(vec3) sun_mean_radiance, real sun_angular_radius,
                            real sun_sine) {
  return sky_irradiance + sun_mean_radiance * (OCEAN_PI * sun_angular_radius * sun_angular_radius * max(sun_sine, 0.0));
}

// Whitecap coverage in the style of Dupuy & Bruneton 2012: the fraction of the pixel whose Jacobian is below the
// breaking threshold, the Jacobian being Gaussian around the resolved value with the standard deviation of its
// filtered-out part.
real ocean_foam_coverage(real jacobian, real threshold, real jacobian_sigma) {
  return 0.5 * ocean_erfc((jacobian - threshold) / (sqrt(2.0) * max(jacobian_sigma, 1e-4)));
}

// One row of the sun's image in the glitter integral: the integral over an azimuth offset delta in [-w, w] of
// p(slope0 + slope_rate * delta), slope0 being the facet slope at the row's centre and slope_rate its derivative
// with respect to the light's azimuth (linear over the row, which is at most the sun's width). Closed form of a
// 1D Gaussian over an interval.
real ocean_slope_pdf_row(IN(vec2) slope0, IN(vec2) slope_rate, IN(vec2) sigma_sq, real half_width) {
  real A = slope_rate.x * slope_rate.x / sigma_sq.x + slope_rate.y * slope_rate.y / sigma_sq.y;
  real B = slope0.x * slope_rate.x / sigma_sq.x + slope0.y * slope_rate.y / sigma_sq.y;
  real C = slope0.x * slope0.x / sigma_sq.x + slope0.y * slope0.y / sigma_sq.y;
  real norm = 1.0 / (2.0 * OCEAN_PI * sqrt(sigma_sq.x * sigma_sq.y));
  if (A * half_width * half_width < 1e-8) return norm * exp(-0.5 * C) * 2.0 * half_width;  // flat over the row
  real centre = B / A;
  real scale = sqrt(0.5 * A);
  real peak = exp(-0.5 * max(C - B * centre, 0.0));
  return norm * peak * sqrt(0.5 * OCEAN_PI / A) * ocean_erf_difference((centre - half_width) * scale,
                                                                          (centre + half_width) * scale);
}

// ---- The sun's image, row by row (the glitter: eq. 3.14 integrated over the refracted disc) --------------------
// At grazing sunset angles the disc spans a good part of a slope standard deviation in slope space (its extent is
// magnified by 1 / h_z), so eq. 3.14's point sun errs by several percent; the glitter integrates instead.

// Half-width in azimuth (rad) of the disc (centre at true altitude sun_altitude, angular radius `radius`) along
// the row of true altitude row_altitude (spherical law of cosines); 0 where the row misses it.
real ocean_disc_row_half_width(real row_altitude, real sun_altitude, real radius) {
  real denominator = max(cos(row_altitude) * cos(sun_altitude), 1e-9);
  real cos_offset = (cos(radius) - sin(row_altitude) * sin(sun_altitude)) / denominator;
  if (cos_offset >= 1.0) return 0.0;
  return acos(max(cos_offset, -1.0));
}

// The mean limb darkening over the whole disc: the area-weighted mean of sum_i c_i mu^i, mu^2 = 1 - r^2, is
// sum_i c_i 2 / (i + 2).
vec3 ocean_disc_limb_darkening(vec3 limb[6]) {
  return limb[0] + (2.0 / 3.0) * limb[1] + 0.5 * limb[2] + 0.4 * limb[3] + (1.0 / 3.0) * limb[4]
       + (2.0 / 7.0) * limb[5];
}

// Tap k of `count` over the image's altitude interval [lowest, highest]: altitude = centre + half sin(theta) with
// theta uniform, so taps crowd the ends and a round disc's area comes out exact (its width ~ cos theta).
void ocean_image_tap(int k, int count, real lowest, real highest, OUT(real) altitude, OUT(real) weight) {
  real half_height = 0.5 * (highest - lowest);
  real theta = OCEAN_PI * ((real(k) + 0.5) / real(count) - 0.5);
  altitude = lowest + half_height * (1.0 + sin(theta));
  weight = half_height * cos(theta) * OCEAN_PI / real(count);
}

// The light direction l of a row at local elevation `elevation` and the sun's azimuth (horizontal unit vector
// sun_horizontal, world frame), in the tangent frame (to_tangent: world -> tangent), and its derivative along
// the row per radian of azimuth (the row's cos(elevation) included: d(omega) = cos(e) de d(azimuth)).
void ocean_row_direction(real elevation, IN(vec2) sun_horizontal, IN(mat3) to_tangent, OUT(vec3) l,
                         OUT(vec3) along_row) {
  real c = cos(elevation);
  l = to_tangent * vec3(sun_horizontal.x * c, sun_horizontal.y * c, sin(elevation));
  along_row = to_tangent * vec3(sun_horizontal.y * c, -sun_horizontal.x * c, 0.0);
}

// d(zeta_h)/ds for a light moving by dl per unit s.
vec2 ocean_facet_slope_rate(IN(vec3) v, IN(vec3) l, IN(vec3) dl) {
  vec3 h = v + l;
  return vec2(-(dl.x * h.z - h.x * dl.z) / (h.z * h.z), -(dl.y * h.z - h.y * dl.z) / (h.z * h.z));
}

// The disc's limb darkening sum_i c_i mu^i per channel (limb[i]: c_i of each channel), by Horner.
vec3 ocean_limb_darkening(vec3 limb[6], real mu) {
  return limb[0] + mu * (limb[1] + mu * (limb[2] + mu * (limb[3] + mu * (limb[4] + mu * limb[5]))));
}

// The limb darkening of a row of the sun's image as the glitter sees it: its mean over the row's azimuth offsets
// delta in [-half_width, half_width], weighted by the slope Gaussian p(slope0 + slope_rate delta) that
// ocean_slope_pdf_row integrates. With delta = half_width sin(theta) the disc's mu is chord cos(theta) (chord:
// the row's half-chord in disc radii; a disc this small is flat), smooth in theta, so 6 Gauss-Legendre nodes in
// theta over the row's part within 3 standard deviations of the weight's peak hold the mean: a rough sea averages
// the whole row, a calm one sees the limb where it mirrors the sun.
vec3 ocean_row_limb_darkening(vec3 limb[6], IN(vec2) slope0, IN(vec2) slope_rate, IN(vec2) sigma_sq, real half_width,
                              real chord) {
  real A = slope_rate.x * slope_rate.x / sigma_sq.x + slope_rate.y * slope_rate.y / sigma_sq.y;
  real B = slope0.x * slope_rate.x / sigma_sq.x + slope0.y * slope_rate.y / sigma_sq.y;
  // The weight's peak and 3 standard deviations, in half-widths; the window is their part of the row (the peak
  // itself may lie past the row's end: the weight is measured from the row's point nearest to it).
  real peak = A > 0.0 ? -B / (A * half_width) : 0.0;
  real nearest = clamp(peak, -1.0, 1.0);
  real reach = A > 0.0 ? 3.0 / (sqrt(A) * half_width) : 2.0;
  real theta_lo = asin(clamp(min(peak - reach, nearest), -1.0, 1.0));
  real theta_hi = asin(clamp(max(peak + reach, nearest), -1.0, 1.0));
  real theta_mid = 0.5 * (theta_hi + theta_lo), theta_half = 0.5 * (theta_hi - theta_lo);
  real sin_mid = sin(theta_mid), cos_mid = cos(theta_mid);
  real nearest_offset = nearest - peak;  // from the peak, in half-widths
  vec3 sum = vec3(0.0);
  real total = 0.0;
  // Gauss-Legendre: the nodes +-0.932470, +-0.661209, +-0.238619 and their weights. A pair of nodes mid +- t
  // shares sin t and cos t (angle addition): 3 sine-cosine pairs instead of 6.
  for (int pair = 0; pair < 3; ++pair) {
    real node = pair == 0 ? 0.9324695142031521 : pair == 1 ? 0.6612093864662645 : 0.2386191860831969;
    real node_weight = pair == 0 ? 0.1713244923791704 : pair == 1 ? 0.3607615730481386 : 0.4679139345726910;
    real cos_t = cos(theta_half * node), sin_t = sin(theta_half * node);
    for (int side = 0; side < 2; ++side) {
      real sign = side == 0 ? -1.0 : 1.0;
      real sin_theta = sin_mid * cos_t + sign * cos_mid * sin_t;
      real cos_theta = max(cos_mid * cos_t - sign * sin_mid * sin_t, 0.0);
      real offset = sin_theta - peak;
      real w = node_weight * cos_theta
             * exp(-0.5 * A * half_width * half_width * (offset * offset - nearest_offset * nearest_offset));
      sum += w * ocean_limb_darkening(limb, chord * cos_theta);
      total += w;
    }
  }
  return total > 0.0 ? sum / total : ocean_limb_darkening(limb, chord * sqrt(1.0 - nearest * nearest));
}

// A row's share of the glitter per unit radiance and per radian of row height: the slope density integrated over
// the row's azimuth extent (+-half_width). Multiply by the row's radiance and tap weight, sum over rows, and
// multiply by ocean_sun_factor() at the image centre.
real ocean_sun_row(IN(vec3) v, IN(vec3) l, IN(vec3) along_row, IN(vec2) sigma_sq, real half_width) {
  if (l.z <= 0.0 || half_width <= 0.0) return 0.0;
  return ocean_slope_pdf_row(ocean_facet_slope(v, l), ocean_facet_slope_rate(v, l, along_row), sigma_sq, half_width);
}
