// The rectangle of pixels at or above an elevation (view_extent.hpp) against every pixel's own ray, for cameras
// level, pitched, rolled, upside down, holding the zenith or the nadir, telephoto to 120 degrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "morgana/sun/view_extent.hpp"

namespace {

using namespace morgana;

TEST(PixelsAtOrAbove, IsTheSmallestRectangleHoldingEveryPixelAtOrAboveTheElevation) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> pitch(-89.0, 89.0), roll(-180.0, 180.0), fov(0.1, 120.0),
      elevation(-0.05, 0.02);
  int empty = 0, full = 0, partial = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Camera camera;
    camera.pitch = glm::radians(trial % 5 == 0 ? 0.5 * (trial % 3) : pitch(random));
    camera.roll = trial % 2 == 0 ? 0.0 : glm::radians(roll(random));
    camera.fov_y = glm::radians(trial % 7 == 0 ? 0.1 + trial % 3 : fov(random));
    camera.aspect = trial % 3 == 0 ? 1.0 : 16.0 / 9.0;
    camera.height_px = trial % 4 == 0 ? 36 : 90;
    const uint32_t height = camera.height_px, width = uint32_t(std::lround(height * camera.aspect));
    const double lowest = trial % 5 == 0 ? -0.5 * camera.fov_y / height : elevation(random);
    uint32_t x0 = width, y0 = height, x1 = 0, y1 = 0;
    for (uint32_t y = 0; y < height; ++y)
      for (uint32_t x = 0; x < width; ++x)
        if (std::asin(camera.ray({(x + 0.5) / width, (y + 0.5) / height}).z) >= lowest) {
          x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x + 1), y1 = std::max(y1, y + 1);
        }
    const sun::PixelRect rect = sun::pixels_at_or_above(camera.gpu(), width, height, lowest);
    const auto describe = [&] {
      return "trial " + std::to_string(trial) + ": pitch " + std::to_string(glm::degrees(camera.pitch)) + " roll " +
             std::to_string(glm::degrees(camera.roll)) + " fov " + std::to_string(glm::degrees(camera.fov_y));
    };
    if (x1 == 0) {
      EXPECT_TRUE(rect.empty()) << describe();
      ++empty;
      continue;
    }
    // Exact: the same pixels' centre rays (one pixel of slack where a ray sits on the elevation within rounding).
    EXPECT_NEAR(double(rect.x), double(x0), 1.0) << describe();
    EXPECT_NEAR(double(rect.y), double(y0), 1.0) << describe();
    EXPECT_NEAR(double(rect.x + rect.width), double(x1), 1.0) << describe();
    EXPECT_NEAR(double(rect.y + rect.height), double(y1), 1.0) << describe();
    EXPECT_LE(rect.x + rect.width, width);
    EXPECT_LE(rect.y + rect.height, height);
    (rect.width == width && rect.height == height ? full : partial) += 1;
  }
  std::printf("%d empty, %d whole, %d partial rectangles\n", empty, full, partial);
  // The sample holds all three kinds, and mostly partial ones (the case that saves work).
  EXPECT_GT(empty, 10);
  EXPECT_GT(full, 10);
  EXPECT_GT(partial, 100);
}

}  // namespace
