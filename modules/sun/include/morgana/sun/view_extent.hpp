#pragma once
// The angular extent of a camera's view: the elevations and azimuths its view rays span.
#include <cstdint>

#include "morgana/engine/camera.hpp"
#include "morgana/engine/export.hpp"

namespace morgana::sun {

struct ViewExtent {
  double elevation_min = 0.0, elevation_max = 0.0;  // rad
  // Azimuths relative to a reference azimuth, unwrapped (rad; azimuth_min may be below -pi): all azimuths when
  // full_circle (the view holds a pole).
  double azimuth_min = 0.0, azimuth_max = 0.0;
  bool full_circle = false;
};

// From the frustum's boundary walked once round (a region that holds neither pole has its extreme elevations and
// azimuths on it); reference_azimuth: rad, clockwise from north.
MORGANA_API ViewExtent view_extent(const CameraGpu& camera, double reference_azimuth);

// A rectangle of a target's pixels (x, y from the top left).
struct PixelRect {
  std::uint32_t x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width == 0 || height == 0; }
};

// The smallest rectangle holding every pixel of a width x height target whose centre ray is at `elevation` (rad)
// or above, for any camera (rolled, upside down, holding the zenith): exact per row and per column, since along a
// line of the image plane the elevation has at most one stationary point. Empty when no pixel is.
MORGANA_API PixelRect pixels_at_or_above(const CameraGpu& camera, std::uint32_t width, std::uint32_t height,
                                         double elevation);

}  // namespace morgana::sun
