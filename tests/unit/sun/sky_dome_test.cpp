// The dome cells a camera sees (sky_dome.hpp): every pixel's view ray falls in a drawn cell.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/glsl_cpp.hpp"
#include "morgana/sky/sky_texture.hpp"
#include "morgana/sun/sky_dome.hpp"

namespace morgana::sun::test_dome {
using namespace morgana::glsl;
#include "common/hosek_wilkie.glsl"
#include "common/sky_texture.glsl"
#include "common/sky_dome.glsl"
}  // namespace morgana::sun::test_dome

namespace {

using namespace morgana;
constexpr int kColumns = int(sky::kSkyTextureWidth), kRows = int(sky::kSkyTextureHeight);

// Whether dome cell (column, row) of a view at (azimuth from the sun, elevation) is among `cells`.
bool covered(const sun::DomeCells& cells, double relative_azimuth, double elevation, double sea_horizon) {
  namespace d = sun::test_dome;
  const int period = d::sky_dome_period(kColumns);
  const double step = d::sky_dome_column_azimuth(1, kColumns);
  const int column = int(std::floor(relative_azimuth / step));
  const int offset = (((column - cells.first_column) % period) + period) % period;
  bool row_ok = false;
  for (int row = cells.first_row; row < cells.first_row + cells.row_count; ++row)
    row_ok |= d::sky_dome_row_elevation(row, sea_horizon, kRows) <= elevation &&
              elevation <= d::sky_dome_row_elevation(row + 1, sea_horizon, kRows);
  return offset < cells.column_count && row_ok;
}

TEST(SkyDome, EveryPixelFallsInADrawnCell) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> pitch(-89.0, 89.0), yaw(0.0, 360.0), fov(0.1, 120.0), sea(-0.03, 0.01);
  int total_cells = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Camera camera;
    camera.pitch = glm::radians(pitch(random));
    camera.yaw = glm::radians(yaw(random));
    camera.fov_y = glm::radians(trial % 4 == 0 ? 0.1 + trial % 7 : fov(random));
    camera.aspect = trial % 3 == 0 ? 1.0 : 16.0 / 9.0;
    const double sun_azimuth = glm::radians(yaw(random)), sea_horizon = sea(random);
    const sun::DomeCells cells = sun::visible_dome_cells(camera.gpu(), sun_azimuth, sea_horizon, kColumns, kRows);
    ASSERT_GE(cells.first_row, -2);
    ASSERT_LE(cells.first_row + cells.row_count, kRows - 1);
    ASSERT_LE(cells.column_count, 2 * (kColumns - 1));
    total_cells += cells.count();
    for (int y = 0; y <= 40; ++y)
      for (int x = 0; x <= 40; ++x) {
        const glm::dvec3 d = camera.ray({x / 40.0, y / 40.0});
        const double relative = std::remainder(std::atan2(d.x, d.y) - sun_azimuth, 2.0 * M_PI);
        ASSERT_TRUE(covered(cells, relative, std::asin(d.z), sea_horizon))
            << "trial " << trial << " pixel " << x << "," << y << " pitch " << glm::degrees(camera.pitch)
            << " fov " << glm::degrees(camera.fov_y);
      }
  }
  std::printf("mean cells per view: %d\n", total_cells / 400);
}

TEST(SkyDome, AHorizonViewDrawsAFewThousandCells) {
  Camera camera;  // the default scene's: 20 degrees, 16:9, 2 degrees up
  camera.fov_y = glm::radians(20.0);
  camera.pitch = glm::radians(2.0);
  const sun::DomeCells cells = sun::visible_dome_cells(camera.gpu(), 0.0, -0.001, kColumns, kRows);
  // 35.6 degrees of azimuth over 0.706-degree columns, elevations -8..12 degrees over rows down to the nadir.
  EXPECT_NEAR(cells.column_count, 51 + 2, 2);
  EXPECT_EQ(cells.first_row, -2);
  EXPECT_NEAR(cells.row_count, 2 + 47 + 1, 2);
}

}  // namespace
