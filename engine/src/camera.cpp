#include "morgana/engine/camera.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "morgana/engine/error.hpp"

namespace morgana {

glm::dvec3 direction_from_angles(double azimuth, double elevation) {
  return {std::sin(azimuth) * std::cos(elevation), std::cos(azimuth) * std::cos(elevation), std::sin(elevation)};
}

namespace {
// The unrolled right axis: horizontal, 90 degrees clockwise from the view azimuth.
glm::dvec3 level_right(double yaw) { return {std::cos(yaw), -std::sin(yaw), 0.0}; }
}  // namespace

glm::dvec3 Camera::forward() const { return direction_from_angles(yaw, pitch); }
glm::dvec3 Camera::right() const {
  const glm::dvec3 level = level_right(yaw);
  return std::cos(roll) * level - std::sin(roll) * glm::cross(level, forward());
}
glm::dvec3 Camera::up() const { return glm::cross(right(), forward()); }

Camera::Pinhole Camera::pinhole() const {
  const double t = std::tan(0.5 * fov_y);
  Pinhole p;
  p.right = right() * t * aspect;
  p.up = up() * t;
  const double width_px = height_px * aspect;
  const glm::dvec2 axis_ndc = principal_ndc + 2.0 * jitter_px / glm::dvec2(width_px, double(height_px));
  p.centre_ray = forward() - axis_ndc.x * p.right + axis_ndc.y * p.up;
  return p;
}

CameraGpu Camera::gpu() const {
  const Pinhole p = pinhole();
  return {glm::vec4(glm::vec3(p.right), 0.0f), glm::vec4(glm::vec3(p.up), 0.0f),
          glm::vec4(glm::vec3(p.centre_ray), 0.0f), glm::vec4(glm::vec3(position), float(fov_y / height_px))};
}

glm::dvec3 Camera::ray(glm::dvec2 uv) const {
  const Pinhole p = pinhole();
  const glm::dvec2 ndc = uv * 2.0 - 1.0;
  return glm::normalize(p.centre_ray + ndc.x * p.right - ndc.y * p.up);
}

glm::dvec2 Camera::depth_projection() const {
  const double n = near_m, f = far_m;
  if (f <= 0.0) return reversed_z ? glm::dvec2(0.0, n) : glm::dvec2(1.0, -n);
  return reversed_z ? glm::dvec2(-n / (f - n), f * n / (f - n)) : glm::dvec2(f / (f - n), -f * n / (f - n));
}

Camera Camera::from_matrices(const glm::dmat4& view_from_world, const glm::dmat4& clip_from_view,
                             uint32_t height_px) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(view_from_world[c][r]) || !std::isfinite(clip_from_view[c][r]))
        throw InputError("Camera::from_matrices: a matrix element is not finite");
  require_range("Camera::from_matrices height_px", height_px, 2, 16384);
  const glm::dmat3 rotation(view_from_world);
  const glm::dmat3 should_be_identity = rotation * glm::transpose(rotation);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (std::abs(should_be_identity[c][r] - (c == r ? 1.0 : 0.0)) > 1e-6 || glm::determinant(rotation) < 0)
        throw InputError("Camera::from_matrices: view_from_world must be a rotation and a translation (no scale, "
                         "shear or mirror)");
  const glm::dmat4& p = clip_from_view;
  const bool perspective = p[2][3] == -1.0 && p[3][3] == 0.0 && p[0][3] == 0.0 && p[1][3] == 0.0 &&
                           p[1][0] == 0.0 && p[0][1] == 0.0 && p[3][0] == 0.0 && p[3][1] == 0.0 &&
                           p[0][2] == 0.0 && p[1][2] == 0.0 && p[0][0] > 0.0 && p[1][1] != 0.0;
  if (!perspective)
    throw InputError("Camera::from_matrices: clip_from_view must be a perspective projection with clip w = -z_view "
                     "(glm::perspectiveRH_ZO or an infinite/reversed variant, no skew)");

  Camera c;
  const glm::dvec3 right = glm::transpose(rotation)[0], up = glm::transpose(rotation)[1];
  const glm::dvec3 forward = -glm::transpose(rotation)[2];
  c.position = -(glm::transpose(rotation) * glm::dvec3(view_from_world[3]));
  c.pitch = std::asin(std::clamp(forward.z, -1.0, 1.0));
  if (glm::length(glm::dvec2(forward)) > 1e-9) {
    c.yaw = std::atan2(forward.x, forward.y);
    const glm::dvec3 level = level_right(c.yaw);
    c.roll = std::atan2(-glm::dot(right, glm::cross(level, forward)), glm::dot(right, level));
  } else {
    c.yaw = std::atan2(-right.y, right.x);  // straight up or down: the right axis is level, all turn is yaw
  }
  const bool flipped = p[1][1] < 0.0;  // already flipped for Vulkan's y-down framebuffer
  const double tan_half_y = 1.0 / std::abs(p[1][1]);
  c.fov_y = 2.0 * std::atan(tan_half_y);
  c.aspect = std::abs(p[1][1]) / p[0][0];
  c.height_px = height_px;
  c.principal_ndc = {-p[2][0], flipped ? -p[2][1] : p[2][1]};
  // z_clip = A w + B with w = -z_view.
  const double A = -p[2][2], B = p[3][2];
  c.reversed_z = B > 0.0;
  if (A == (c.reversed_z ? 0.0 : 1.0)) {
    c.near_m = std::abs(B);
    c.far_m = 0.0;
  } else if (c.reversed_z) {
    c.near_m = B / (1.0 - A);
    c.far_m = -B / A;
  } else {
    c.near_m = -B / A;
    c.far_m = B / (1.0 - A);
  }
  if (!(c.near_m > 0.0) || !(c.far_m == 0.0 || c.far_m > c.near_m) || !std::isfinite(c.far_m))
    throw InputError("Camera::from_matrices: the projection's depth range is not a perspective one onto [0, 1] "
                     "(near " + std::to_string(c.near_m) + " m, far " + std::to_string(c.far_m) + " m)");
  return c;
}

}  // namespace morgana
