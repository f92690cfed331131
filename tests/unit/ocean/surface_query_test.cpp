// SurfaceQuery on the CPU: its two texel methods against each other and against the FFTW reference of the field,
// the sampler's texel convention, the inversion of the choppy displacement, the velocity against finite differences,
// a flat sea, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "morgana/engine/error.hpp"
#include "morgana/ocean/surface_query.hpp"
#include "morgana/testkit/wave_field.hpp"

namespace morgana::ocean {
namespace {

OceanWavesSettings sea(double wind, double choppiness = 1, std::uint32_t size = 64, std::uint32_t cascades = 2) {
  OceanWavesSettings s;
  s.spectrum.wind_speed_mps = wind;
  s.spectrum.wind_direction_rad = 0.4;
  s.size = size;
  s.cascade_count = cascades;
  s.largest_patch_m = 300;
  s.seed = 5;
  s.choppiness = choppiness;
  return s;
}

std::vector<glm::dvec2> random_points(std::size_t count, double extent_m, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-extent_m, extent_m);
  std::vector<glm::dvec2> points(count);
  for (glm::dvec2& p : points) p = {coordinate(random), coordinate(random)};
  return points;
}

double max_difference(const glm::dvec4& a, const glm::dvec4& b) {
  const glm::dvec4 d = glm::abs(a - b);
  return std::max(std::max(d.x, d.y), std::max(d.z, d.w));
}

// The FFTW reference (tests/testkit) of every cascade's texels at t, as a texel source (no rate).
TexelSource reference_texels(const OceanWavesSettings& settings, double t, std::vector<WaveField>& fields) {
  const WaveAmplitudes amplitudes = wave_amplitudes(settings);
  for (std::size_t c = 0; c < amplitudes.cascades.size(); ++c)
    fields.push_back(
        compute_wave_field(amplitudes.spectrum, amplitudes.cascades[c], amplitudes.h0[c], t, settings.choppiness));
  return field_texels(fields);
}

TEST(OceanSurfaceQuery, DirectSumAndKissFftEqualTheFftwReference) {
  for (double t : {0.0, 123.4, 4.0e9}) {
    const OceanWavesSettings settings = sea(12);
    const SurfaceQuery query(settings);
    const std::vector<glm::dvec2> points = random_points(40, 500, 3);
    std::vector<FieldSample> direct(points.size()), fft(points.size());
    query.field(points, t, direct, TexelMethod::direct_sum);
    query.field(points, t, fft, TexelMethod::fft);
    std::vector<WaveField> fields;
    const TexelSource reference = reference_texels(settings, t, fields);
    double direct_fft = 0, direct_reference = 0, scale = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const FieldSample want = sample_field(reference, query.patch_m(), settings.size, points[i]);
      direct_fft = std::max({direct_fft, max_difference(direct[i].displacement, fft[i].displacement),
                             max_difference(direct[i].slope, fft[i].slope),
                             max_difference(direct[i].rate, fft[i].rate)});
      direct_reference = std::max({direct_reference, max_difference(direct[i].displacement, want.displacement),
                                   max_difference(direct[i].slope, want.slope)});
      scale = std::max(scale, std::abs(want.displacement.z));
    }
    std::printf("  t %.4g s: max |direct - kissfft| %.3g, |direct - fftw| %.3g (field up to %.3g m)\n", t, direct_fft,
                direct_reference, scale);
    EXPECT_GT(scale, 0.3) << "a 12 m/s sea has waves";
    EXPECT_LT(direct_fft, 1e-11);
    // The query's phase is the GPU's, exact to 2^-32 turn (1.5e-9 rad); the reference reduces ω·t mod 2π in
    // double (~4e-6 rad at 4e9 s).
    EXPECT_LT(direct_reference, t < 1e6 ? 1e-8 : 1e-4);
  }
}

TEST(OceanSurfaceQuery, TexelCentresSitHalfATexelFromTheGridOrigin) {
  // The sampler reads texel i unmixed at uv = (i + ½)/n: the field's grid point i·patch/n is half a texel before.
  const OceanWavesSettings settings = sea(10);
  const SurfaceQuery query(settings);
  std::vector<WaveField> fields;
  const TexelSource reference = reference_texels(settings, 50, fields);
  const TexelSource first_cascade = [&](std::uint32_t c, std::uint32_t column, std::uint32_t row) {
    return c == 0 ? reference(c, column, row) : FieldSample{};
  };
  const double spacing = query.patch_m()[0] / settings.size;
  for (std::uint32_t i : {0u, 7u, 63u}) {
    const FieldSample at_centre = sample_field(first_cascade, query.patch_m(), settings.size,
                                               glm::dvec2(i + 0.5, 3.5) * spacing);
    EXPECT_NEAR(at_centre.displacement.z, fields[0].displacement[3 * settings.size + i].z, 1e-12) << i;
  }
}

TEST(OceanSurfaceQuery, InversionFindsTheGridPointAboveEachPoint) {
  for (double wind : {8.0, 25.0}) {
    const SurfaceQuery query(sea(wind, 1.2));
    const std::vector<glm::dvec2> points = random_points(200, 800, 11);
    std::vector<SurfaceSample> samples(points.size());
    query.query(points, 77.7, samples);
    std::vector<glm::dvec2> grid_points;
    for (const SurfaceSample& s : samples) grid_points.push_back(s.grid_point_m);
    std::vector<FieldSample> at_grid(points.size());
    query.field(grid_points, 77.7, at_grid);
    double worst_residual = 0, worst_check = 0, largest_shift = 0;
    std::uint32_t most_iterations = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      worst_residual = std::max(worst_residual, samples[i].residual_m);
      most_iterations = std::max(most_iterations, samples[i].iterations);
      // Independently: the displaced grid point is the asked point, its height is height_m.
      const glm::dvec2 displaced = grid_points[i] + glm::dvec2(at_grid[i].displacement);
      worst_check = std::max({worst_check, glm::length(displaced - points[i]),
                              std::abs(at_grid[i].displacement.z - samples[i].height_m)});
      largest_shift = std::max(largest_shift, glm::length(grid_points[i] - points[i]));
    }
    std::printf("  %g m/s: residual <= %.3g m after <= %u iterations, grid point up to %.3g m from (x, y)\n", wind,
                worst_residual, most_iterations, largest_shift);
    EXPECT_GT(largest_shift, 0.2) << "choppy waves move the grid point";
    EXPECT_LT(worst_residual, 1e-6) << wind;
    EXPECT_LT(worst_check, 1e-6) << wind;
  }
}

TEST(OceanSurfaceQuery, VelocityIsTheTimeDerivativeOfTheSurface) {
  const double t = 300, dt = 1e-4;
  // Choppy: d/dt of the displaced grid point (p + λD(p, t), h(p, t)) at fixed p.
  const SurfaceQuery choppy(sea(15, 1));
  const std::vector<glm::dvec2> points = random_points(50, 400, 17);
  std::vector<SurfaceSample> samples(points.size());
  choppy.query(points, t, samples);
  std::vector<glm::dvec2> grid_points;
  for (const SurfaceSample& s : samples) grid_points.push_back(s.grid_point_m);
  std::vector<FieldSample> before(points.size()), after(points.size());
  choppy.field(grid_points, t - dt, before);
  choppy.field(grid_points, t + dt, after);
  double worst = 0, fastest = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3 finite_difference = glm::dvec3(after[i].displacement - before[i].displacement) / (2 * dt);
    worst = std::max(worst, glm::length(finite_difference - samples[i].velocity));
    fastest = std::max(fastest, glm::length(samples[i].velocity));
  }
  std::printf("  choppy: |velocity - finite difference| <= %.3g m/s, speeds up to %.3g m/s\n", worst, fastest);
  EXPECT_GT(fastest, 0.5);
  EXPECT_LT(worst, 2e-5);
  // Without choppiness the grid point is (x, y): velocity.z is d/dt of height_m itself.
  const SurfaceQuery vertical(sea(15, 0));
  std::vector<SurfaceSample> now(points.size()), earlier(points.size()), later(points.size());
  vertical.query(points, t, now);
  vertical.query(points, t - dt, earlier);
  vertical.query(points, t + dt, later);
  double worst_vertical = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst_vertical =
        std::max(worst_vertical, std::abs((later[i].height_m - earlier[i].height_m) / (2 * dt) - now[i].velocity.z));
    EXPECT_EQ(now[i].velocity.x, 0.0);
  }
  std::printf("  no choppiness: |dh/dt - finite difference of height_m| <= %.3g m/s\n", worst_vertical);
  EXPECT_LT(worst_vertical, 2e-5);
}

TEST(OceanSurfaceQuery, NormalIsTheSharedFormulaOfTheSummedField) {
  const SurfaceQuery query(sea(10, 0));
  const std::vector<glm::dvec2> points = random_points(30, 300, 23);
  std::vector<SurfaceSample> samples(points.size());
  std::vector<FieldSample> fields(points.size());
  query.query(points, 12, samples);
  query.field(points, 12, fields);
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Without choppiness: (-hx, -hy, 1) normalised.
    const glm::dvec3 want = glm::normalize(glm::dvec3(-fields[i].slope.x, -fields[i].slope.y, 1));
    EXPECT_NEAR(glm::length(samples[i].normal), 1, 1e-12);
    EXPECT_LT(glm::length(samples[i].normal - want), 1e-12) << i;
  }
}

TEST(OceanSurfaceQuery, ZeroWindIsFlatAndStill) {
  const SurfaceQuery query(sea(0, 1, 256, 3));
  EXPECT_EQ(query.mode_count(), 0u);
  for (const glm::dvec2 xy : random_points(10, 1e4, 29)) {
    const SurfaceSample s = query.query(xy, 1e6);
    EXPECT_EQ(s.height_m, 0.0);
    EXPECT_EQ(s.normal, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.velocity, glm::dvec3(0));
    EXPECT_EQ(s.residual_m, 0.0);
  }
}

TEST(OceanSurfaceQuery, BadInputIsAnInputErrorNamingTheParameter) {
  const SurfaceQuery query(sea(10));
  const auto message = [&](glm::dvec2 xy, double t) {
    try {
      query.query(xy, t);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const double nan = std::nan(""), inf = INFINITY;
  EXPECT_NE(message({nan, 0}, 1).find("x (m)"), std::string::npos) << message({nan, 0}, 1);
  EXPECT_NE(message({0, inf}, 1).find("y (m)"), std::string::npos) << message({0, inf}, 1);
  for (double t : {-1.0, 4.3e9, nan, inf}) {
    const std::string m = message({0, 0}, t);
    EXPECT_NE(m.find("t (s)"), std::string::npos) << m;
    EXPECT_NE(m.find("4.29e+09"), std::string::npos) << m;
  }
  std::vector<glm::dvec2> points(3);
  std::vector<SurfaceSample> too_few(2);
  EXPECT_THROW(query.query(points, 1, too_few), InputError);
  OceanWavesSettings chopped = sea(10);
  chopped.choppiness = 5;
  EXPECT_THROW(SurfaceQuery{chopped}, InputError);
}

}  // namespace
}  // namespace morgana::ocean
