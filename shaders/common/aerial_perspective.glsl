// Haze between the eye and a point (docs/design.md §6.7): Beer-Lambert extinction through an exponential
// atmosphere of air molecules (Rayleigh) and aerosol (turbidity), and the sky's own radiance as the light
// scattered into the ray. Shared subset (docs/design.md §11): compiled as C++ by modules/sky/src/aerial_perspective.cpp.
//
// Sea-level scattering coefficients ([Preetham 1999] appendix A.3):
//   Rayleigh  beta_R(l) = 8 pi^3 (n^2 - 1)^2 / (3 N l^4) (6 + 3 p_n) / (6 - 7 p_n), n = 1.0003, N = 2.545e25 m^-3,
//             p_n = 0.035 (depolarisation): 1.36e-5 / m at 550 nm;
//   aerosol   turbidity T = (tau_R + tau_M) / tau_R (the paper's definition), here at 550 nm: with scale heights
//             H_R = 8 km, H_M = 1.2 km, beta_M(550) = (T - 1) beta_R(550) H_R / H_M, and beta_M ~ (2 pi / l)^(v - 2)
//             with Junge's v = 4 (the paper's).
// Optical depth along a straight ray from eye height h0 at elevation e (sin e = s) to distance d, per component:
//   tau = beta exp(-h0 / H) d (1 - exp(-x)) / x,  x = s d / H   (flat Earth: at 20 km the curvature lifts a
//   level ray by 31 m, 3% of H_M).
// In-scatter, for a constant source function J along the ray: L_in(d) = J (1 - T(d)) and the sky seen along the
// ray is L_sky = J (1 - T(inf)) (nothing lies behind the air), so L_in(d) = L_sky (1 - T(d)) / (1 - T(inf)):
// 0 at d = 0, the sky itself at d = inf (a level or downward ray: T(inf) = 0, the horizon's sky).
#ifndef MORGANA_AERIAL_PERSPECTIVE_GLSL
#define MORGANA_AERIAL_PERSPECTIVE_GLSL

const real HAZE_RAYLEIGH_SCALE_HEIGHT_M = 8000.0;
const real HAZE_AEROSOL_SCALE_HEIGHT_M = 1200.0;
const real HAZE_REFERENCE_NM = 550.0;  // the wavelength the turbidity is defined at
const real HAZE_ENDLESS_LENGTH_M = 1e30;  // a ray that never leaves the air (level or downward): T(inf) = 0

// Sea-level Rayleigh scattering coefficient (1/m) at a wavelength in nm.
real haze_rayleigh_coefficient(real wavelength_nm) {
  real n_minus_1 = 0.0003;
  real n2_minus_1 = n_minus_1 * (2.0 + n_minus_1);  // n^2 - 1 without cancelling in float
  real lambda_um = wavelength_nm * 1e-3;
  real lambda4 = lambda_um * lambda_um * lambda_um * lambda_um * 1e-24;  // m^4
  real pi = 3.14159265358979323846;
  return 8.0 * pi * pi * pi * n2_minus_1 * n2_minus_1 / (3.0 * 2.545e25 * lambda4) * (6.0 + 3.0 * 0.035) / (6.0 - 7.0 * 0.035);
}

// Sea-level aerosol extinction coefficient (1/m) at a wavelength in nm for a turbidity in [1, 10].
real haze_aerosol_coefficient(real wavelength_nm, real turbidity) {
  real ratio = HAZE_REFERENCE_NM / wavelength_nm;
  return (turbidity - 1.0) * haze_rayleigh_coefficient(HAZE_REFERENCE_NM)
       * (HAZE_RAYLEIGH_SCALE_HEIGHT_M / HAZE_AEROSOL_SCALE_HEIGHT_M) * ratio * ratio;
}

// exp(-h0 / H) d (1 - exp(-x)) / x with x = s d / H: the length of sea-level air equivalent to the ray (m).
real haze_equivalent_length(real eye_height_m, real sin_elevation, real distance_m, real scale_height_m) {
  real x = sin_elevation * distance_m / scale_height_m;
  real shape = abs(x) < 1e-3 ? 1.0 - 0.5 * x + x * x / 6.0 : (1.0 - exp(-x)) / x;
  // A long downward ray overflows to infinity: held at the endless length (no 0 x inf for an absent component).
  return min(exp(-eye_height_m / scale_height_m) * distance_m * shape, HAZE_ENDLESS_LENGTH_M);
}

// The same to the end of the air: finite for a rising ray only.
real haze_escape_length(real eye_height_m, real sin_elevation, real scale_height_m) {
  return sin_elevation > 0.0 ? exp(-eye_height_m / scale_height_m) * scale_height_m / sin_elevation
                             : HAZE_ENDLESS_LENGTH_M;
}

// Optical depth from the two components' equivalent lengths (rayleigh_length, aerosol_length) at a wavelength.
real haze_optical_depth(real wavelength_nm, real turbidity, real rayleigh_length, real aerosol_length) {
  return haze_rayleigh_coefficient(wavelength_nm) * rayleigh_length
       + haze_aerosol_coefficient(wavelength_nm, turbidity) * aerosol_length;
}

// The in-scattered fraction of the sky's radiance along the ray, (1 - T(d)) / (1 - T(inf)).
real haze_inscatter_fraction(real transmittance, real escape_transmittance) {
  return (1.0 - transmittance) / max(1.0 - escape_transmittance, 1e-30);
}

#endif
