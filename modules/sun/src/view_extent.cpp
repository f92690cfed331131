#include "morgana/sun/view_extent.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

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
