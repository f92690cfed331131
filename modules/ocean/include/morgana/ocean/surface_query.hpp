#pragma once
// The sea's surface at any (x, y, t) on the CPU, equal to the GPU field the surface pass samples (buoyancy,
// floating objects; docs/design.md §9.6): the same h0, phase (ocean_phase.glsl) and packed spectra
// (ocean_spectrum_update.glsl) as OceanWaves, the texels of the inverse FFT in double, and the sampler's bilinear
// REPEAT reconstruction at uv = x / patch_m[c], summed over the cascades with weight 1 (the unfiltered field: the
// vertex shader's cascade_weight fades cascades by the screen's grid cell, which a world query has not).
#include <complex>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "morgana/engine/export.hpp"
#include "morgana/ocean/cascade.hpp"
#include "morgana/ocean/ocean_waves.hpp"

namespace morgana::ocean {

// The field at an undisplaced grid point p, summed over cascades: displacement = (λDx, λDy, h, λDxy) m,
// slope = (hx, hy, λDxx, λDyy), rate = d/dt of displacement (m/s; its w, d(λDxy)/dt, is carried along unused).
struct FieldSample {
  glm::dvec4 displacement{0};
  glm::dvec4 slope{0};
  glm::dvec4 rate{0};
};

// The surface point above a horizontal world point (x, y) at time t.
struct SurfaceSample {
  double height_m = 0;           // h(p) of the grid point p whose displaced position p + λD(p) is (x, y)
  glm::dvec3 normal{0, 0, 1};    // unit, upward: ocean_surface_normal of the summed fields at p
  glm::dvec3 velocity{0};        // m/s: d/dt (p + λD(p, t), h(p, t)) at fixed p, the water surface's own motion
  glm::dvec2 grid_point_m{0};    // p
  double residual_m = 0;         // |p + λD(p) - (x, y)| after the iterations
  std::uint32_t iterations = 0;  // of the inversion
};

// Texel (column, row) of cascade c at the query's time: what the GPU's field image holds there (rate: its time
// derivative). A source may compute texels on demand; surface_above calls it for the 4 texels around each point.
using TexelSource = std::function<FieldSample(std::uint32_t cascade, std::uint32_t column, std::uint32_t row)>;

// The sampler's reconstruction: per cascade, bilinear between the 4 texels around s = p · size / patch_m[c] - ½
// (texel centres sit at (i + ½) / size in uv), wrapping (REPEAT), summed with weight 1.
MORGANA_API FieldSample sample_field(const TexelSource& texels, std::span<const double> patch_m, std::uint32_t size,
                                     glm::dvec2 p);

// Inverts p + λD(p) = xy by a fixed-point iteration of the Newton map (the summed Jacobian ocean_jacobian of the
// sampled fields as its derivative; a plain step p ← xy - λD(p) where it is below ¼, near folds) until the
// residual is below residual_goal_m or after max_iterations, then the surface there.
inline constexpr double surface_residual_goal_m = 1e-7;
inline constexpr std::uint32_t surface_max_iterations = 16;
MORGANA_API SurfaceSample surface_above(const TexelSource& texels, std::span<const double> patch_m,
                                        std::uint32_t size, glm::dvec2 xy);

// How the texels are computed: the whole grid at t by a double-precision inverse FFT (KissFFT's kissfft<double>),
// or direct summation of the modes at only the texels the points need. `automatic` picks the cheaper by counts.
enum class TexelMethod { automatic, direct_sum, fft };

class MORGANA_API SurfaceQuery {
 public:
  // The sea OceanWaves::set(settings) builds. Throws InputError for parameters out of range.
  explicit SurfaceQuery(const OceanWavesSettings& settings);
  // The sea OceanWaves::set_amplitudes(sea.spectrum, sea.cascades, sea.h0, choppiness) builds.
  SurfaceQuery(const WaveAmplitudes& sea, double choppiness);

  // The surface above each xy[i] at time t (s, [0, 4.29e9)) into out[i] (out.size() == xy.size()). Throws
  // InputError naming the parameter for a non-finite x or y, or t outside its range.
  void query(std::span<const glm::dvec2> xy, double t, std::span<SurfaceSample> out,
             TexelMethod method = TexelMethod::automatic) const;
  SurfaceSample query(glm::dvec2 xy, double t, TexelMethod method = TexelMethod::automatic) const;
  // The field at undisplaced grid points (no inversion): what the vertex shader samples at sea_xy = p.
  void field(std::span<const glm::dvec2> p, double t, std::span<FieldSample> out,
             TexelMethod method = TexelMethod::automatic) const;

  const std::vector<Cascade>& cascades() const { return cascades_; }
  const std::vector<double>& patch_m() const { return patch_m_; }
  std::size_t mode_count() const;  // non-zero modes over all cascades
  // The method `automatic` picks for point_count points.
  TexelMethod choose(std::size_t point_count) const;

  // One cascade's non-zero modes (FFT order index, its wave vector, h0 pair and phase split).
  struct Mode {
    std::uint32_t column, row;
    glm::dvec2 k;           // rad/m
    glm::dvec4 h0_pair;     // (h0(k), conj(h0(-k))), m
    std::uint32_t turns_fraction_hi, turns_fraction_lo;  // frac(ω/2π), 64-bit fixed point (ocean_phase.glsl)
    double turns_per_second;                             // ω/2π
  };

 private:
  // The field's texels at t for a batch of points, after checking the batch (`api` names the caller in errors).
  TexelSource texels(const char* api, std::span<const glm::dvec2> points, std::size_t out_size, double t,
                     TexelMethod method) const;

  std::vector<Cascade> cascades_;
  std::vector<double> patch_m_;
  std::vector<std::vector<Mode>> modes_;  // per cascade
  double choppiness_ = 1;
};

}  // namespace morgana::ocean
