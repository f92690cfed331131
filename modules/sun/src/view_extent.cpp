#include "morgana/sun/view_extent.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <glm/glm.hpp>

#include "common/glsl_cpp.hpp"

namespace morgana::sun {
namespace {

double wrap_pi(double angle) { return std::remainder(angle, 2.0 * M_PI); }

// Whether a direction is inside the view frustum.
bool in_view(const glsl::CameraGpu& camera, const glm::dvec3& d) {
  const glm::dvec3 clip = glsl::camera_project(camera, d);
  return clip.z > 0.0 && std::abs(clip.x) <= clip.z && std::abs(clip.y) <= clip.z;
}

// The highest sine of elevation along the segment a + t b, t in [0, 1], of unnormalised rays: the ends, and where
// d/dt [(a_z + t b_z) / |a + t b|] = 0, which is linear in t.
double highest_sine(const glm::dvec3& a, const glm::dvec3& b) {
  const auto sine = [&](double t) { return (a.z + t * b.z) / glm::length(a + t * b); };
  double highest = std::max(sine(0.0), sine(1.0));
  const double denominator = b.z * glm::dot(a, b) - a.z * glm::dot(b, b);
  if (denominator != 0.0) {
    const double t = (a.z * glm::dot(a, b) - b.z * glm::dot(a, a)) / denominator;
    if (t > 0.0 && t < 1.0) highest = std::max(highest, sine(t));
  }
  return highest;
}

// The first and one past the last index i < count for which reaches(i); {0, 0} if none.
template <typename Reaches>
std::pair<std::uint32_t, std::uint32_t> index_span(std::uint32_t count, const Reaches& reaches) {
  std::uint32_t first = 0, last = count;
  while (first < count && !reaches(first)) ++first;
  if (first == count) return {0, 0};
  while (!reaches(last - 1)) --last;
  return {first, last};
}

}  // namespace

PixelRect pixels_at_or_above(const CameraGpu& camera, std::uint32_t width, std::uint32_t height, double elevation) {
  const glsl::CameraGpu view = glsl::camera_gpu(camera);
  // The unnormalised ray through NDC (x, y), camera.glsl's camera_ray before its normalisation.
  const auto ray = [&](double x, double y) {
    return glm::dvec3(view.centre_ray) + x * glm::dvec3(view.right) - y * glm::dvec3(view.up);
  };
  const auto ndc = [](std::uint32_t i, std::uint32_t count) { return (2.0 * i + 1.0) / count - 1.0; };
  const double x0 = ndc(0, width), x1 = ndc(width - 1, width), y0 = ndc(0, height), y1 = ndc(height - 1, height);
  const double threshold = std::sin(elevation);
  const auto [top, bottom] = index_span(height, [&](std::uint32_t row) {
    const double y = ndc(row, height);
    return highest_sine(ray(x0, y), ray(x1, y) - ray(x0, y)) >= threshold;
  });
  const auto [left, right] = index_span(width, [&](std::uint32_t column) {
    const double x = ndc(column, width);
    return highest_sine(ray(x, y0), ray(x, y1) - ray(x, y0)) >= threshold;
  });
  if (bottom == top || right == left) return {};
  return {left, top, right - left, bottom - top};
}

ViewExtent view_extent(const CameraGpu& camera, double reference_azimuth) {
  const glsl::CameraGpu view = glsl::camera_gpu(camera);
  constexpr int kPerEdge = 64;
  ViewExtent v{M_PI, -M_PI, 0.0, 0.0, false};
  double azimuth = 0.0, previous = 0.0;
  for (int i = 0; i <= 4 * kPerEdge; ++i) {
    const double t = double(i % kPerEdge) / kPerEdge * 2.0 - 1.0;
    const int edge = (i / kPerEdge) % 4;
    const glm::dvec2 ndc = edge == 0 ? glm::dvec2(t, -1.0) : edge == 1 ? glm::dvec2(1.0, t)
                         : edge == 2 ? glm::dvec2(-t, 1.0) : glm::dvec2(-1.0, -t);
    const glm::dvec3 d = glsl::camera_ray(view, 0.5 * (ndc + 1.0));
    v.elevation_min = std::min(v.elevation_min, std::asin(d.z));
    v.elevation_max = std::max(v.elevation_max, std::asin(d.z));
    const double relative = wrap_pi(std::atan2(d.x, d.y) - reference_azimuth);
    if (i == 0) {
      azimuth = v.azimuth_min = v.azimuth_max = relative;
    } else {
      const double step = wrap_pi(relative - previous);
      v.full_circle |= std::abs(step) > 0.5 * M_PI;  // passing next to a pole: the sampled walk may miss azimuths
      azimuth += step;
      v.azimuth_min = std::min(v.azimuth_min, azimuth);
      v.azimuth_max = std::max(v.azimuth_max, azimuth);
    }
    previous = relative;
  }
  const bool zenith = in_view(view, {0.0, 0.0, 1.0});
  const bool nadir = in_view(view, {0.0, 0.0, -1.0});
  if (zenith) v.elevation_max = 0.5 * M_PI;
  if (nadir) v.elevation_min = -0.5 * M_PI;
  // A walk round a pole turns by 2 pi.
  v.full_circle |= zenith || nadir || v.azimuth_max - v.azimuth_min > 1.5 * M_PI;
  return v;
}

}  // namespace morgana::sun
