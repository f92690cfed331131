#include "surface_grid.hpp"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>

#include "common/glsl_cpp.hpp"

namespace morgana::ocean::detail {

namespace {
double ray_altitude(const CameraGpu& camera, double u, double v) {
  const glm::dvec3 ray = glsl::camera_ray(glsl::camera_gpu(camera), {u, v});
  return std::asin(std::clamp(ray.z, -1.0, 1.0));
}
}  // namespace

double screen_v_at_altitude(const CameraGpu& camera, double u, double altitude) {
  // Down a screen column the altitude falls monotonically while the camera is rolled by under 90 degrees; search v
  // in [-2, 3] (beyond the screen). Rolled further, the top is below the horizon: the grid covers the screen.
  double top = -2, bottom = 3;
  if (ray_altitude(camera, u, top) < altitude) return -std::numeric_limits<double>::infinity();
  if (ray_altitude(camera, u, bottom) > altitude) return std::numeric_limits<double>::infinity();
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (top + bottom);
    (ray_altitude(camera, u, mid) > altitude ? top : bottom) = mid;
  }
  return 0.5 * (top + bottom);
}

namespace {
// How far below the screen's bottom edge (in v) the grid must reach so that a crest crest_m high there still has
// grid under it: the crest rises by atan(crest / distance) over the level sea seen at the edge, at most a quarter
// of the screen (an eye looking steeply down sees the crests from above: they rise little on the screen).
double crest_margin_v(const CameraGpu& camera, std::uint32_t height, double crest_m, double eye_height_m) {
  const double depression = -ray_altitude(camera, 0.5, 1.0);
  if (!(crest_m > 0.0) || !(depression > 0.0)) return 0.0;
  const double distance = eye_height_m / std::tan(depression);
  const double rise_px = std::atan(crest_m / distance) / camera.position.w;
  return std::min(rise_px / height, 0.25);
}
}  // namespace

GridLayout grid_layout(const CameraGpu& camera, std::uint32_t width, std::uint32_t height, double cell_px,
                       double sea_horizon, double crest_m, double eye_height_m) {
  GridLayout grid;
  grid.du = cell_px / width;
  grid.dv = cell_px / height;
  grid.cell_angle = cell_px * camera.position.w;
  grid.u0 = -grid.du;
  const std::uint32_t columns = std::uint32_t(std::ceil((1 + 2 * grid.du) / grid.du)) + 1;
  // The horizon curve's highest point: its extremes sit at the centre or the edges (no roll), sample a few more.
  double v_top = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 8; ++i) v_top = std::min(v_top, screen_v_at_altitude(camera, grid.u0 + i * (1 + 2 * grid.du) / 8, sea_horizon));
  const double v_bottom = 1 + grid.dv + crest_margin_v(camera, height, crest_m, eye_height_m);
  if (!(v_top < v_bottom)) return grid;  // sea entirely below the screen (or NaN camera): draw nothing
  grid.v0 = std::max(v_top - grid.dv, -grid.dv);
  grid.columns = columns;
  grid.rows = std::uint32_t(std::ceil((v_bottom - grid.v0) / grid.dv)) + 1;
  return grid;
}

}  // namespace morgana::ocean::detail
