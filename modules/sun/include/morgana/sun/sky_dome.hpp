#pragma once
// The part of the sky pass's dome (shaders/common/sky_dome.glsl) a camera sees: the cells the pass draws.
#include "morgana/engine/camera.hpp"

namespace morgana::sun {

// Dome cells [first_column, first_column + column_count) x [first_row, first_row + row_count); a cell spans
// dome columns k, k + 1 and rows r, r + 1. first_column is in [0, period); column_count <= period.
struct DomeCells {
  int first_column = 0, column_count = 0;
  int first_row = -2, row_count = 0;
  int count() const { return column_count * row_count; }
};

// Every cell that a view ray of `camera` can fall in (a cell of margin on each side). texture_columns/rows: the
// sky texture's size; sun_azimuth (rad, clockwise from north); sea_horizon: apparent altitude (rad).
DomeCells visible_dome_cells(const CameraGpu& camera, double sun_azimuth, double sea_horizon, int texture_columns,
                             int texture_rows);

}  // namespace morgana::sun
