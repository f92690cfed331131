#include "morgana/sun/sky_dome.hpp"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "shared_glsl.hpp"

namespace morgana::sun {
namespace {

double wrap_pi(double angle) { return std::remainder(angle, 2.0 * M_PI); }

// Whether a direction is inside the view frustum (the camera's axes are orthogonal, forward unit).
bool in_view(const glm::dvec3& d, const glm::dvec3& forward, const glm::dvec3& right, const glm::dvec3& up) {
  const double w = glm::dot(d, forward);
  if (w <= 0.0) return false;
  return std::abs(glm::dot(d, right)) <= glm::dot(right, right) * w && std::abs(glm::dot(d, up)) <= glm::dot(up, up) * w;
}

// The dome row whose cell (row, row + 1) holds elevation e.
int row_of(double elevation, double sea_horizon, int rows) {
  if (elevation < std::min(sea_horizon, 0.0)) return -2;
  if (elevation < 0.0) return -1;
  return std::min(int(std::floor((rows - 1) * std::sqrt(elevation / (0.5 * M_PI)))), rows - 2);
}

}  // namespace

DomeCells visible_dome_cells(const CameraGpu& camera, double sun_azimuth, double sea_horizon, int texture_columns,
                             int texture_rows) {
  const glm::dvec3 forward(camera.forward), right(camera.right), up(camera.up);
  const int period = glsl::sky_dome_period(texture_columns);
  const double column_step = glsl::sky_dome_column_azimuth(1, texture_columns);

  // The frustum's boundary, walked once round: the extreme elevations and azimuths of a region that holds neither
  // pole lie on it.
  constexpr int kPerEdge = 64;
  double elevation_min = M_PI, elevation_max = -M_PI;
  double azimuth = 0.0, azimuth_min = 0.0, azimuth_max = 0.0, previous = 0.0;
  bool full_circle = false;
  for (int i = 0; i <= 4 * kPerEdge; ++i) {
    const double t = double(i % kPerEdge) / kPerEdge * 2.0 - 1.0;
    const int edge = (i / kPerEdge) % 4;
    const glm::dvec2 ndc = edge == 0 ? glm::dvec2(t, -1.0) : edge == 1 ? glm::dvec2(1.0, t)
                         : edge == 2 ? glm::dvec2(-t, 1.0) : glm::dvec2(-1.0, -t);
    const glm::dvec3 d = glm::normalize(forward + ndc.x * right - ndc.y * up);
    elevation_min = std::min(elevation_min, std::asin(d.z));
    elevation_max = std::max(elevation_max, std::asin(d.z));
    const double relative = wrap_pi(std::atan2(d.x, d.y) - sun_azimuth);
    if (i == 0) {
      azimuth = azimuth_min = azimuth_max = relative;
    } else {
      const double step = wrap_pi(relative - previous);
      full_circle |= std::abs(step) > 0.5 * M_PI;  // passing next to a pole: the sampled walk may miss azimuths
      azimuth += step;
      azimuth_min = std::min(azimuth_min, azimuth);
      azimuth_max = std::max(azimuth_max, azimuth);
    }
    previous = relative;
  }
  const bool zenith = in_view({0.0, 0.0, 1.0}, forward, right, up);
  const bool nadir = in_view({0.0, 0.0, -1.0}, forward, right, up);
  if (zenith) elevation_max = 0.5 * M_PI;
  if (nadir) elevation_min = -0.5 * M_PI;
  // A walk round a pole turns by 2 pi.
  full_circle |= zenith || nadir || azimuth_max - azimuth_min > 1.5 * M_PI;

  DomeCells cells;
  if (full_circle) {
    cells.first_column = 0;
    cells.column_count = period;
  } else {
    const int first = int(std::floor(azimuth_min / column_step)) - 1;
    const int last = int(std::ceil(azimuth_max / column_step)) + 1;
    cells.first_column = ((first % period) + period) % period;
    cells.column_count = std::min(last - first, period);
  }
  cells.first_row = std::max(row_of(elevation_min, sea_horizon, texture_rows) - 1, -2);
  const int last_row = std::min(row_of(elevation_max, sea_horizon, texture_rows) + 1, texture_rows - 2);
  cells.row_count = last_row - cells.first_row + 1;
  return cells;
}

}  // namespace morgana::sun
