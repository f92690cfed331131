// ocean::SurfaceQuery (CPU, double) against the GPU field on lavapipe: 1000 points over seeds, winds from calm to a
// gale and times up to 4e9 s, each reconstructed from OceanWaves' field image read back with the sampler's bilinear
// REPEAT model and the same inversion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "gpu_test.hpp"
#include "morgana/ocean/surface_query.hpp"
#include "morgana/testkit/gpu_wave_field.hpp"

namespace morgana::ocean {
namespace {

class OceanSurfaceQueryGpu : public test::GpuTest {};

TEST_F(OceanSurfaceQueryGpu, HeightWithinAMillimetreOfTheGpuFieldAtAThousandPoints) {
  struct Sea {
    double wind_mps;
    std::uint64_t seed;
  };
  const Sea seas[] = {{0, 1}, {3, 2}, {10, 3}, {25, 4}};  // calm, light air, moderate, gale
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1500, 1500), unit(0, 1);
  constexpr std::size_t points_per_time = 50;
  OceanWaves waves(ctx);
  double worst = 0, worst_normal = 0, highest = 0, worst_residual = 0;
  std::size_t compared = 0;
  for (const Sea& sea : seas) {
    OceanWavesSettings settings;  // the scenes' sea: 256², 3 cascades over 1000 m, choppiness 1
    settings.spectrum.wind_speed_mps = sea.wind_mps;
    settings.spectrum.wind_direction_rad = 2 * pi * unit(random);
    settings.seed = sea.seed;
    waves.set(settings);
    const SurfaceQuery query(settings);
    for (double t : {0.0, 1e3 * unit(random), 1e6 * unit(random), 1e6 - 0.37, 4.0e9 + 0.123}) {
      std::vector<glm::dvec2> xy(points_per_time);
      for (glm::dvec2& p : xy) p = {coordinate(random), coordinate(random)};
      std::vector<SurfaceSample> cpu(xy.size());
      query.query(xy, t, cpu);
      const GpuWaveFields gpu = compute_gpu_wave_fields(ctx, waves, t);
      const TexelSource gpu_texels = field_texels(gpu.cascades);
      double worst_here = 0;
      for (std::size_t i = 0; i < xy.size(); ++i) {
        const SurfaceSample g = surface_above(gpu_texels, query.patch_m(), settings.size, xy[i]);
        const double difference = std::abs(g.height_m - cpu[i].height_m);
        worst_here = std::max(worst_here, difference);
        worst_normal = std::max(worst_normal, glm::length(g.normal - cpu[i].normal));
        highest = std::max(highest, std::abs(cpu[i].height_m));
        worst_residual = std::max(worst_residual, cpu[i].residual_m);
        EXPECT_LT(difference, 1e-3) << "wind " << sea.wind_mps << " t " << t << " point " << xy[i].x << ", "
                                    << xy[i].y << ": cpu " << cpu[i].height_m << " gpu " << g.height_m;
        ++compared;
      }
      worst = std::max(worst, worst_here);
      std::printf("  wind %4.1f m/s seed %llu t %.6g s: max |cpu - gpu| %.3g m\n", sea.wind_mps,
                  (unsigned long long)sea.seed, t, worst_here);
    }
  }
  std::printf("  %zu points: max |height cpu - gpu| %.3g m, max |normal difference| %.3g, heights up to %.3g m, "
              "inversion residual <= %.3g m\n",
              compared, worst, worst_normal, highest, worst_residual);
  EXPECT_EQ(compared, 1000u);
  EXPECT_GT(highest, 3.0) << "the gale has waves of metres";
  EXPECT_LT(worst_normal, 1e-3);
}

}  // namespace
}  // namespace morgana::ocean
