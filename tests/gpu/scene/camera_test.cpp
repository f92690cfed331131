// The host's camera in the assembled frame: roll, a position off the origin, sub-pixel jitter (each must move the
// picture as a real camera would), measured on linear HDR frames (alpha: 0 on sea pixels, 1 on sky).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "gpu_test.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace {

using morgana::scene::Renderer;
constexpr uint32_t kWidth = 160, kHeight = 90;

class CameraTest : public morgana::test::GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    morgana::scene::Scene s = morgana::scene::builtin_scene("default");
    s.width = kWidth;
    s.height = kHeight;
    scene = s;
  }
  morgana::Camera camera() const {
    morgana::Camera c;
    c.position = {0.0, 0.0, scene.camera.height_m};
    c.yaw = glm::radians(scene.camera.yaw_deg);
    c.pitch = glm::radians(scene.camera.pitch_deg);
    c.fov_y = glm::radians(scene.camera.fov_deg);
    c.aspect = double(kWidth) / kHeight;
    c.height_px = kHeight;
    return c;
  }
  std::vector<float> render(const morgana::Camera& c) {
    Renderer renderer(ctx);
    renderer.set_scene(scene);
    return morgana::scene::render_offline(ctx, renderer, true, c).rgba;
  }
  static float at(const std::vector<float>& f, uint32_t x, uint32_t y, int channel) {
    return f[(size_t(y) * kWidth + x) * 4 + channel];
  }
  // The first sea row of a column (alpha 0), from the top.
  static int horizon_row(const std::vector<float>& f, uint32_t x) {
    for (uint32_t y = 0; y < kHeight; ++y)
      if (at(f, x, y, 3) == 0.0f) return int(y);
    return int(kHeight);
  }
  morgana::scene::Scene scene;
};

TEST_F(CameraTest, RollTiltsTheHorizonByItsAngle) {
  morgana::Camera c = camera();
  c.pitch = glm::radians(-4.0);  // the horizon in the middle of the frame
  const std::vector<float> level = render(c);
  c.roll = glm::radians(10.0);
  const std::vector<float> rolled = render(c);
  // Level: one horizon row across the frame; rolled right: it rises to the right by tan(roll) per pixel.
  EXPECT_EQ(horizon_row(level, 20), horizon_row(level, kWidth - 21));
  const double slope = double(horizon_row(rolled, 20) - horizon_row(rolled, kWidth - 21)) / double(kWidth - 41);
  EXPECT_NEAR(slope, std::tan(glm::radians(10.0)), 0.02);
}

TEST_F(CameraTest, UpsideDownIsTheImageTurnedByHalfATurn) {
  morgana::Camera c = camera();
  const std::vector<float> level = render(c);
  c.roll = glm::radians(180.0);
  const std::vector<float> turned = render(c);
  double sum = 0.0, mean = 0.0;
  int mask_differs = 0;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      mask_differs += at(turned, x, y, 3) != at(level, kWidth - 1 - x, kHeight - 1 - y, 3);
      for (int ch = 0; ch < 3; ++ch) {
        sum += std::abs(at(turned, x, y, ch) - at(level, kWidth - 1 - x, kHeight - 1 - y, ch));
        mean += at(level, x, y, ch);
      }
    }
  EXPECT_LE(mask_differs, int(kWidth) * 2) << "the sea mask turned with the image (a row of edge pixels at most)";
  EXPECT_LT(sum / mean, 0.03) << "relative mean difference from the turned image";
}

TEST_F(CameraTest, AwayFromTheOriginTheHorizonAndSeaStatisticsStayTheWavesDiffer) {
  morgana::Camera c = camera();
  const std::vector<float> origin = render(c);
  c.position = {123456.7, -76543.2, scene.camera.height_m};
  const std::vector<float> away = render(c);
  for (uint32_t x : {5u, 80u, 150u}) EXPECT_EQ(horizon_row(origin, x), horizon_row(away, x)) << "column " << x;
  auto sea_stats = [](const std::vector<float>& f) {
    std::vector<double> g;
    for (size_t p = 0; p < f.size() / 4; ++p)
      if (f[4 * p + 3] == 0.0f) g.push_back(f[4 * p + 1]);
    const double mean = std::accumulate(g.begin(), g.end(), 0.0) / g.size();
    double var = 0.0;
    for (double v : g) var += (v - mean) * (v - mean);
    return std::pair{mean, std::sqrt(var / g.size())};
  };
  const auto [mean_origin, sd_origin] = sea_stats(origin);
  const auto [mean_away, sd_away] = sea_stats(away);
  EXPECT_NEAR(mean_away / mean_origin, 1.0, 0.1);
  EXPECT_NEAR(sd_away / sd_origin, 1.0, 0.25);
  // Where the grid resolves waves (the near sea), other waves: more than 5% of the sea pixels change by over 2%.
  double differing = 0.0, sea = 0.0;
  for (size_t p = 0; p < origin.size() / 4; ++p)
    if (origin[4 * p + 3] == 0.0f) {
      ++sea;
      differing += std::abs(origin[4 * p + 1] - away[4 * p + 1]) > 0.02 * mean_origin;
    }
  EXPECT_GT(differing, 0.05 * sea) << "the waves under a moved camera are other waves";
}

TEST_F(CameraTest, JitterMovesTheImageByTheSubPixelOffset) {
  morgana::Camera c = camera();
  // A tilted horizon crosses the rows at every sub-pixel phase, so its mean row over the columns follows the
  // image to a few hundredths of a pixel.
  c.pitch = glm::radians(-4.0);
  c.roll = glm::radians(10.0);
  auto mean_horizon = [&](const std::vector<float>& f) {
    double sum = 0.0;
    for (uint32_t x = 0; x < kWidth; ++x) sum += horizon_row(f, x);
    return sum / kWidth;
  };
  const double still = mean_horizon(render(c));
  for (double jitter : {0.5, -0.25}) {
    c.jitter_px = {0.0, jitter};
    EXPECT_NEAR(mean_horizon(render(c)) - still, jitter, 0.06) << "jitter " << jitter << " px down";
  }
  // Whole pixels: the content moves exactly (sky only, 5 to 55 degrees up: every pixel is the sky at its ray).
  c = camera();
  c.pitch = glm::radians(30.0);
  const std::vector<float> level = render(c);
  c.jitter_px = {1.0, 0.0};
  const std::vector<float> right = render(c);
  c.jitter_px = {0.0, 1.0};
  const std::vector<float> down = render(c);
  double right_error = 0.0, down_error = 0.0, total = 0.0;
  for (uint32_t y = 1; y < kHeight; ++y)
    for (uint32_t x = 1; x < kWidth; ++x) {
      right_error += std::abs(at(right, x, y, 2) - at(level, x - 1, y, 2));
      down_error += std::abs(at(down, x, y, 2) - at(level, x, y - 1, 2));
      total += at(level, x, y, 2);
    }
  EXPECT_LT(right_error / total, 1e-4);
  EXPECT_LT(down_error / total, 1e-4);
}

TEST_F(CameraTest, HostMatricesGiveTheCameraTheyDescribe) {
  morgana::Camera c = camera();
  c.roll = 0.3;
  c.position = {5.0, -7.0, 12.0};
  const morgana::CameraGpu expected = c.gpu();
  // The host's matrices of the same camera: view from the axes, a glm-style flipped projection.
  glm::dmat4 view(1.0);
  const glm::dvec3 r = c.right(), u = c.up(), f = c.forward();
  for (int i = 0; i < 3; ++i) {
    view[i][0] = r[i];
    view[i][1] = u[i];
    view[i][2] = -f[i];
  }
  view[3] = glm::dvec4(-glm::dot(r, c.position), -glm::dot(u, c.position), glm::dot(f, c.position), 1.0);
  glm::dmat4 projection(0.0);
  const double t = std::tan(0.5 * c.fov_y);
  projection[0][0] = 1.0 / (t * c.aspect);
  projection[1][1] = -1.0 / t;
  projection[2][2] = -1.0;
  projection[2][3] = -1.0;
  projection[3][2] = -c.near_m;
  const morgana::CameraGpu got = morgana::Camera::from_matrices(view, projection, kHeight).gpu();
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(got.right[i], expected.right[i], 1e-6);
    EXPECT_NEAR(got.up[i], expected.up[i], 1e-6);
    EXPECT_NEAR(got.centre_ray[i], expected.centre_ray[i], 1e-6);
    EXPECT_NEAR(got.position[i], expected.position[i], 1e-5);
  }
}

TEST_F(CameraTest, BadHostCamerasSkipTheFrameNamingTheParameter) {
  std::string message;
  morgana::scene::RendererOptions options;
  options.on_error = [&](const std::string& m) { message = m; };
  Renderer renderer(ctx, options);
  renderer.set_scene(scene);
  morgana::Camera c = camera();
  c.aspect = 1.0;
  EXPECT_THROW(morgana::scene::render_offline(ctx, renderer, true, c), morgana::Error);
  EXPECT_NE(message.find("camera: aspect 1"), std::string::npos) << message;
  c = camera();
  c.jitter_px = {3.0, 0.0};
  EXPECT_THROW(morgana::scene::render_offline(ctx, renderer, true, c), morgana::Error);
  EXPECT_NE(message.find("camera.jitter_px.x"), std::string::npos) << message;
  EXPECT_THROW(morgana::Camera::from_matrices(glm::dmat4(2.0), glm::dmat4(1.0), 90), morgana::InputError);
}

}  // namespace
