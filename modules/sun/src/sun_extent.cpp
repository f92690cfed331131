#include "morgana/sun/sun_extent.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "common/glsl_cpp.hpp"
#include "morgana/sun/view_extent.hpp"

namespace morgana::sun {

ApparentBox apparent_box(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands,
                         double sun_elevation, double sun_azimuth, double solar_radius, double margin) {
  ApparentBox box;
  const double reach = solar_radius + margin;
  for (const SunBand& band : bands)
    for (const auto& interval : table.apparent_intervals_imaging(band.table_row, sun_elevation - reach, sun_elevation + reach)) {
      box.altitude_lo = box.empty ? interval[0] : std::min(box.altitude_lo, interval[0]);
      box.altitude_hi = box.empty ? interval[1] : std::max(box.altitude_hi, interval[1]);
      box.empty = false;
    }
  if (box.empty) return box;
  // A disc of angular radius `reach` spans asin(sin reach / cos alt) of azimuth at altitude alt; the widest where
  // |alt| is largest (in apparent and true altitude alike: refraction is vertical).
  const double widest = std::max({std::abs(box.altitude_lo), std::abs(box.altitude_hi), std::abs(sun_elevation) + reach});
  const double ratio = std::sin(reach) / std::cos(std::min(widest, M_PI / 2));
  box.azimuth = sun_azimuth;
  box.azimuth_half_width = (ratio >= 1.0 || !std::isfinite(ratio)) ? M_PI : std::asin(ratio);
  return box;
}

ScreenRect screen_rect(const CameraGpu& camera, const ApparentBox& box) {
  if (box.empty) return {};
  const glsl::CameraGpu view = glsl::camera_gpu(camera);
  ScreenRect r{1.0, 1.0, 0.0, 0.0};
  constexpr int kSteps = 8;
  bool behind = false, in_front = false;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j) {
      const double altitude = box.altitude_lo + (box.altitude_hi - box.altitude_lo) * i / kSteps;
      const double azimuth = box.azimuth + box.azimuth_half_width * (2.0 * j / kSteps - 1.0);
      const glm::dvec3 d = direction_from_angles(azimuth, std::clamp(altitude, -M_PI / 2, M_PI / 2));
      const glm::dvec3 clip = glsl::camera_project(view, d);
      if (clip.z <= 1e-3) {
        behind = true;
        continue;
      }
      in_front = true;
      const double ndc_x = clip.x / clip.z, ndc_y = clip.y / clip.z;
      r.u0 = std::min(r.u0, 0.5 * (ndc_x + 1.0)), r.u1 = std::max(r.u1, 0.5 * (ndc_x + 1.0));
      r.v0 = std::min(r.v0, 0.5 * (ndc_y + 1.0)), r.v1 = std::max(r.v1, 0.5 * (ndc_y + 1.0));
    }
  if (!in_front) return {};                        // wholly behind the eye
  if (behind) {
    // Across the eye's plane, where projection fails: the whole screen if the box's angles meet the view's.
    const ViewExtent view = view_extent(camera, box.azimuth);
    const bool altitudes_meet = box.altitude_lo <= view.elevation_max && box.altitude_hi >= view.elevation_min;
    const double half_width = box.azimuth_half_width;
    bool azimuths_meet = view.full_circle || half_width >= M_PI;
    for (double turn : {-2.0 * M_PI, 0.0, 2.0 * M_PI})  // the view's unwrapped azimuths may pass +-pi
      azimuths_meet |= view.azimuth_min <= turn + half_width && view.azimuth_max >= turn - half_width;
    return altitudes_meet && azimuths_meet ? ScreenRect{0.0, 0.0, 1.0, 1.0} : ScreenRect{};
  }
  r.u0 = std::max(r.u0, 0.0), r.v0 = std::max(r.v0, 0.0), r.u1 = std::min(r.u1, 1.0), r.v1 = std::min(r.v1, 1.0);
  return r;
}

}  // namespace morgana::sun
