#pragma once
// The projected grid's extent on the screen (CPU): from one cell above the sea horizon's highest point down below
// the screen by one cell and the most a crest can rise there, one cell beyond each side, so displaced edges never
// open a gap.
#include <cstdint>

#include "morgana/engine/camera.hpp"

namespace morgana::ocean::detail {

struct GridLayout {
  std::uint32_t columns = 0, rows = 0;  // vertices; 0 rows: no sea on screen
  double u0 = 0, v0 = 0, du = 0, dv = 0;
  double cell_angle = 0;  // rad, the cell's angular size
};

// Screen v (0 top, 1 bottom) at which the screen column u looks at apparent altitude `altitude` (rad); -inf /
// +inf when the whole column is above / below it.
double screen_v_at_altitude(const CameraGpu& camera, double u, double altitude);

// crest_m: the most the waves raise the sea above its mean (m, >= 0), eye_height_m: the eye's above it (m, > 0).
GridLayout grid_layout(const CameraGpu& camera, std::uint32_t width, std::uint32_t height, double cell_px,
                       double sea_horizon, double crest_m, double eye_height_m);

}  // namespace morgana::ocean::detail
