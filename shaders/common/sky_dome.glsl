// The sky pass's dome (sun_sky_dome.vert): a mesh in the sky texture's own parameter space, one vertex per texel
// centre, so the rasteriser interpolates texel values as bilinear filtering would and no pixel samples the
// texture (on lavapipe one texture sample per pixel costs ~5 ms at 720p, design.md §7). Shared subset
// (design.md §4); needs hosek_wilkie.glsl and sky_texture.glsl.
//
// Columns: column k is the azimuth pi k / (columns - 1) from the sun's; 2 (columns - 1) columns make the full
// circle and column k reads the folded texel column (the map is mirror-symmetric about the sun's vertical).
// Rows: row r >= 0 is texel row r; row -1 is the sea horizon (or the horizon, if the sea horizon is above it)
// and row -2 the nadir. Below row 0 the colour is row 0's, the sky's defined value below the horizon.

int sky_dome_period(int columns) { return 2 * (columns - 1); }

// Azimuth from the sun's (rad) of dome column `column` (any integer).
real sky_dome_column_azimuth(int column, int columns) {
    return HOSEK_WILKIE_PI * real(column) / real(columns - 1);
}

// The texel column that dome column `column` (>= 0) reads.
int sky_dome_texel_column(int column, int columns) {
    int period = sky_dome_period(columns);
    int turn = column % period;
    return turn < columns ? turn : period - turn;
}

// Elevation (rad) of dome row `row` in [-2, rows - 1]; sea_horizon: apparent altitude of the sea horizon (rad).
real sky_dome_row_elevation(int row, real sea_horizon, int rows) {
    if (row <= -2) return -0.5 * HOSEK_WILKIE_PI;
    if (row == -1) return min(sea_horizon, 0.0);
    return sky_texture_angles(vec2(0.0, real(row) / real(rows - 1))).x;
}
