// The dome grid a camera sees (sky_dome.hpp): every pixel's view ray falls in a drawn cell; texel spacing near
// the sun and the horizon, every other texel elsewhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/glsl_cpp.hpp"
#include "morgana/sky/sky_texture.hpp"
#include "morgana/sun/sky_dome.hpp"

namespace {

using namespace morgana;
constexpr int kColumns = int(sky::kSkyTextureWidth), kRows = int(sky::kSkyTextureHeight);

struct Lists {
  std::vector<int> columns, rows;
  double low = 0.0, high = 0.0;  // rad: the lowest and highest rows' elevations
};
Lists lists(const sun::DomeGrid& grid) {
  Lists l;
  for (int i = 0; i < grid.column_count; ++i) l.columns.push_back(grid.column(i));
  for (int j = 0; j < grid.row_count; ++j) l.rows.push_back(grid.row(j));
  l.low = grid.row_elevation(0);
  l.high = grid.row_elevation(grid.row_count - 1);
  return l;
}

// Whether a view at (azimuth from the sun, elevation) lies in a cell of the grid.
bool covered(const Lists& grid, double relative_azimuth, double elevation) {
  const double period = 2.0 * M_PI, step = glsl::sky_dome_column_azimuth(1, kColumns);
  const double first = grid.columns.front() * step, last = grid.columns.back() * step;
  const double azimuth = first + std::fmod(std::fmod(relative_azimuth - first, period) + period, period);
  return azimuth <= last && grid.low <= elevation && elevation <= grid.high;
}

TEST(SkyDome, EveryPixelFallsInADrawnCell) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> pitch(-89.0, 89.0), yaw(0.0, 360.0), fov(0.1, 120.0), sea(-0.03, 0.01),
      sun(-5.0, 90.0);
  std::size_t total_cells = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Camera camera;
    camera.pitch = glm::radians(pitch(random));
    camera.yaw = glm::radians(yaw(random));
    camera.fov_y = glm::radians(trial % 4 == 0 ? 0.1 + trial % 7 : fov(random));
    camera.aspect = trial % 3 == 0 ? 1.0 : 16.0 / 9.0;
    const double sun_azimuth = glm::radians(yaw(random)), sea_horizon = sea(random);
    const sun::DomeGrid dome =
        sun::visible_dome_grid(camera.gpu(), sun_azimuth, glm::radians(sun(random)), sea_horizon, kColumns, kRows);
    const Lists grid = lists(dome);
    ASSERT_GE(grid.columns.size(), 2u);
    ASSERT_GE(grid.rows.size(), 2u);
    ASSERT_GE(grid.columns.front(), 0);
    ASSERT_LE(grid.columns.back() - grid.columns.front(), 2 * (kColumns - 1));
    ASSERT_TRUE(std::is_sorted(grid.columns.begin(), grid.columns.end()));
    ASSERT_TRUE(std::is_sorted(grid.rows.begin(), grid.rows.end()));
    ASSERT_GE(grid.rows.front(), -2);
    ASSERT_LE(grid.rows.back(), kRows - 1);
    for (std::size_t i = 1; i < grid.columns.size(); ++i) ASSERT_LE(grid.columns[i] - grid.columns[i - 1], 2);
    for (std::size_t i = 1; i < grid.rows.size(); ++i) ASSERT_LE(grid.rows[i] - grid.rows[i - 1], 2);
    total_cells += dome.cells();
    for (int y = 0; y <= 40; ++y)
      for (int x = 0; x <= 40; ++x) {
        const glm::dvec3 ray = camera.ray({x / 40.0, y / 40.0});
        const double relative = std::atan2(ray.x, ray.y) - sun_azimuth;
        ASSERT_TRUE(covered(grid, relative, std::asin(ray.z)))
            << "trial " << trial << " pixel " << x << "," << y << " pitch " << glm::degrees(camera.pitch)
            << " fov " << glm::degrees(camera.fov_y);
      }
  }
  std::printf("mean cells per view: %zu\n", total_cells / 400);
}

TEST(SkyDome, FineNearTheSunAndTheHorizonCoarseElsewhere) {
  Camera camera;  // the default scene's: 20 degrees, 16:9, 2 degrees up, looking at the sun
  camera.fov_y = glm::radians(20.0);
  camera.pitch = glm::radians(2.0);
  const double step = glsl::sky_dome_column_azimuth(1, kColumns);
  const sun::DomeGrid dome = sun::visible_dome_grid(camera.gpu(), 0.0, 0.0, -0.001, kColumns, kRows);
  const Lists grid = lists(dome);
  // The sun's column (0 mod 510) is a vertex, and every texel within 12 degrees of it.
  for (std::size_t i = 1; i < grid.columns.size(); ++i) {
    const double azimuth = std::remainder(grid.columns[i] * step, 2.0 * M_PI);
    const int spacing = grid.columns[i] - grid.columns[i - 1];
    if (std::abs(azimuth) < glm::radians(sun::kDomeFineAzimuthDeg)) {
      EXPECT_EQ(spacing, 1) << glm::degrees(azimuth);
    }
    if (std::abs(azimuth) > glm::radians(sun::kDomeFineAzimuthDeg + 2.0)) {
      EXPECT_EQ(spacing, 2) << glm::degrees(azimuth);
    }
  }
  EXPECT_NE(std::count_if(grid.columns.begin(), grid.columns.end(), [](int k) { return k % 510 == 0; }), 0);
  // Rows: the skirt, the sea horizon, every texel row up to 2 degrees, then every other one (a sun at the horizon
  // has no window of its own).
  EXPECT_EQ(grid.rows[0], -2);
  EXPECT_EQ(grid.rows[1], -1);
  for (std::size_t i = 2; i < grid.rows.size(); ++i)
    EXPECT_EQ(grid.rows[i] - grid.rows[i - 1], grid.rows[i] <= dome.row_windows.x ? 1 : 2) << grid.rows[i];
  EXPECT_NEAR(glm::degrees(glsl::sky_dome_row_elevation(dome.row_windows.x, 0.0, 0.0, kRows)), sun::kDomeFineHorizonDeg, 0.3);
  // A high sun's elevation gets every texel row.
  Camera high = camera;
  high.pitch = glm::radians(30.0);
  const sun::DomeGrid high_dome = sun::visible_dome_grid(high.gpu(), 0.0, glm::radians(30.0), -0.001, kColumns, kRows);
  for (int j = 1; j < high_dome.row_count; ++j)
    if (std::abs(high_dome.row_elevation(j) - glm::radians(30.0)) < glm::radians(11.0)) {
      EXPECT_EQ(high_dome.row(j) - high_dome.row(j - 1), 1) << high_dome.row(j);
    }
  // 35.6 degrees of azimuth: 7 texel columns each side at 0.706 degrees, then every other one out to 17.8 deg.
  EXPECT_NEAR(double(grid.columns.size()), 2 * 7 + 2 * 9 + 3, 3);
  EXPECT_NEAR(double(dome.cells()), 34 * 35, 150);
}

TEST(SkyDome, AHighViewAwayFromTheSunSkipsEveryOtherTexel) {
  Camera camera;
  camera.fov_y = glm::radians(30.0);
  camera.pitch = glm::radians(45.0);
  camera.yaw = glm::radians(180.0);
  const Lists grid = lists(sun::visible_dome_grid(camera.gpu(), 0.0, 0.0, -0.001, kColumns, kRows));
  for (std::size_t i = 1; i < grid.columns.size(); ++i) EXPECT_EQ(grid.columns[i] - grid.columns[i - 1], 2);
  for (std::size_t i = 1; i < grid.rows.size(); ++i) EXPECT_EQ(grid.rows[i] - grid.rows[i - 1], 2);
}

// The closed forms walk exactly the dome indices their rule puts on the grid.
TEST(SkyDome, GridIndicesFollowTheirRule) {
  for (int fine : {1, 17, 35, 255}) {
    std::vector<int> walked, ruled;
    for (int i = 0; i < 3 * (kColumns - 1 + fine); ++i) walked.push_back(glsl::sky_dome_grid_column(i, fine, kColumns));
    for (int k = walked.front(); k <= walked.back(); ++k) {
      const int texel = glsl::sky_dome_texel_column(k, kColumns);
      if (texel <= fine || k % 2 == 1) ruled.push_back(k);
    }
    EXPECT_EQ(walked, ruled) << "fine " << fine;
  }
  for (glm::ivec3 windows : {glm::ivec3(44, 44, 44), glm::ivec3(44, 60, 80), glm::ivec3(0, 0, 126), glm::ivec3(10, 10, 30)}) {
    std::vector<int> walked, ruled;
    const int count = glsl::sky_dome_grid_row_count(windows, kRows);
    for (int j = 0; j < count; ++j) walked.push_back(glsl::sky_dome_grid_row(j, windows, kRows));
    for (int r = -2; r < kRows; ++r)
      if (r <= windows.x || (r >= windows.y && r <= windows.z) || r % 2 == 0 || r == kRows - 1) ruled.push_back(r);
    EXPECT_EQ(walked, ruled) << windows.x << " " << windows.y << " " << windows.z;
  }
}

}  // namespace
