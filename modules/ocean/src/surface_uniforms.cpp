#include "surface_uniforms.hpp"

#include <algorithm>
#include <cmath>

#include "morgana/atmosphere/table_library.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/sky/aerial_perspective.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"

namespace morgana::ocean::detail {

namespace {
constexpr double kEarthRadius_m = 6378120.0;  // docs/design.md §7.3
// Below this the sea would be a perfect mirror and the slope density a delta: the variance floor makes the
// smallest glitter lobe (2 sigma ~ 0.5 degree) about the sun's own size.
constexpr double kVarianceFloor = 2e-5;

void validate_frame(const SurfaceFrame& f, const atmosphere::RefractionTable& table) {
  require_range("sea colour (r)", f.sea_colour.r, 0, 1);
  require_range("sea colour (g)", f.sea_colour.g, 0, 1);
  require_range("sea colour (b)", f.sea_colour.b, 0, 1);
  require_range("foam albedo", f.foam_albedo, 0, 1);
  require_range("foam jacobian", f.foam_jacobian, -1, 1);
  require_range("choppiness", f.choppiness, 0, 4);
  require_range("grid cell (px)", f.grid_cell_px, 2, 64);
  require_range("sky taps", f.sky_taps, 1, 16);
  require_range("wave height (m)", f.wave_height_m, 0, 100);
  if (f.haze_turbidity != 0.0) require_range("haze turbidity (0: none)", f.haze_turbidity, 1, 10);
  require_range("pre-exposure", f.pre_exposure, 1e-12, 1);
  require_range("sun direction (length)", glm::length(f.sun_direction), 0.999, 1.001);
  const double h0 = table.settings.observer_height_m;
  // A real-time host's table may be a neighbouring height step while the exact one builds (TableLibrary).
  const double tolerance = 1.0 + atmosphere::kNearbyEyeHeight;
  require_range("camera height (m) vs the refraction table's observer", f.camera.position.z, h0 / tolerance - 1e-3,
                h0 * tolerance + 1e-3);
  if (h0 <= 0) throw InputError("refraction table: observer height must be > 0 m for a sea surface");
  const glm::dvec3 eye = f.eye_position.value_or(glm::dvec3(f.camera.position));
  require_range("eye position x (m)", eye.x, -1e7, 1e7);
  require_range("eye position y (m)", eye.y, -1e7, 1e7);
  if (glm::length(eye - glm::dvec3(f.camera.position)) > 1.0 + 1e-6 * glm::length(eye))
    throw InputError("SurfaceFrame: eye_position must be the camera's position (in double)");
}
}  // namespace

SurfaceSetup surface_setup(const OceanWavesOutputs& waves, const atmosphere::RefractionTable& table,
                           const SurfaceFrame& frame) {
  validate_frame(frame, table);
  if (waves.cascade_count == 0 || waves.cascade_count > 4 || waves.cascades.size() != waves.cascade_count)
    throw Error("OceanSurfacePass: the waves are not set up (OceanWaves::set, then add)");
  // The grid follows the camera's pixels (its height_px and aspect are the target's).
  const CameraGpu& camera = frame.camera;
  const double fov_y = 2 * std::atan(glm::length(glm::dvec3(camera.up)));
  const std::uint32_t height = std::uint32_t(std::lround(fov_y / camera.position.w));
  const std::uint32_t width = std::uint32_t(std::lround(height * glm::length(glm::dvec3(camera.right)) /
                                                         glm::length(glm::dvec3(camera.up))));
  require_range("camera height (px)", double(height), 2, 16384);
  require_range("camera width (px)", double(width), 2, 16384);
  const std::size_t row = table.green_band();
  const double sea_horizon = table.sea_horizon[row];
  // The highest crests of a sea of significant height Hs stand up to about Hs above the mean (a typical one Hs/2).
  const detail::GridLayout grid = grid_layout(camera, width, height, frame.grid_cell_px, sea_horizon,
                                              frame.wave_height_m, table.settings.observer_height_m);
  const std::uint32_t max_rows = std::uint32_t(std::ceil((1 + 2 * grid.dv) / grid.dv)) + 2;

  SurfaceSetup setup;
  setup.grid = grid;
  setup.max_rows = std::max(max_rows, grid.rows);
  SurfaceUniforms& u = setup.uniforms;
  const glm::dvec3 eye = frame.eye_position.value_or(glm::dvec3(camera.position));
  u.camera = camera;
  const double sun_altitude = std::asin(std::clamp(frame.sun_direction.z, -1.0, 1.0));
  u.sun_direction = glm::vec3(frame.sun_direction);
  u.sun_true_altitude = float(sun_altitude);
  u.sun_radiance = glm::vec3(frame.sun.radiance);
  u.sun_reference_air_mass = float(frame.sun.reference_air_mass);
  u.sun_optical_depth = glm::vec3(frame.sun.optical_depth);
  for (int i = 0; i < 6; ++i) u.sun_limb_darkening[i] = glm::vec4(glm::vec3(frame.sun.limb_darkening[i]), 0.0f);
  u.sun_angular_radius = float(sky::kSolarRadius);
  // The apparent altitudes whose rays reach the sun's disc (one interval around all of its images).
  const auto intervals = table.apparent_intervals_imaging(row, sun_altitude - sky::kSolarRadius,
                                                          sun_altitude + sky::kSolarRadius);
  if (!intervals.empty()) u.sun_image_altitudes = {float(intervals.front()[0]), float(intervals.back()[1])};
  u.sun_table_row = float(row);
  u.sun_image_visible = intervals.empty() ? 0.0f : 1.0f;
  u.sky_irradiance = glm::vec3(frame.sky_irradiance);
  u.foam_albedo = float(frame.foam_albedo);
  u.sea_colour = glm::vec3(frame.sea_colour);
  u.choppiness = float(frame.choppiness);
  const double wind = waves.wind_direction_rad;
  u.downwind = {float(std::cos(wind)), float(std::sin(wind))};
  u.foam_jacobian = float(frame.foam_jacobian);
  u.observer_height = float(table.settings.observer_height_m);
  u.grid_size = {float(grid.columns), float(grid.rows)};
  u.grid_cell_angle = float(grid.cell_angle);
  u.sea_horizon = float(sea_horizon);
  u.grid_origin_uv = {float(grid.u0), float(grid.v0)};
  u.grid_step_uv = {float(grid.du), float(grid.dv)};
  u.earth_radius = float(kEarthRadius_m);
  u.depth_projection = glm::vec2(frame.depth_projection);
  for (int k = 0; k < 4; ++k) {
    const bool used = k < int(table.axis.segments.size());
    u.axis_start[k] = float(used ? table.axis.segments[k].start : table.axis.end + 1.0);
    u.axis_step[k] = float(used ? table.axis.segments[k].step : 1.0);
    u.axis_first_texel[k] = float(used ? table.axis.segments[k].first_texel : 0);
  }
  u.axis_end = float(table.axis.end);
  u.axis_last_texel = float(table.axis.base_count - 1);
  u.bennett = glm::vec4(float(table.observer_pressure_hpa), float(table.observer_temperature_c),
                        float(table.bennett_scale[row]), float(table.air_mass_scale[row]));
  u.unresolved_slope_variance = {float(std::max(waves.unresolved_slope_variance_wind.x, 0.0)),
                                 float(std::max(waves.unresolved_slope_variance_wind.y, 0.0))};
  u.variance_floor = float(kVarianceFloor);
  for (std::uint32_t c = 0; c < waves.cascade_count; ++c) {
    const Cascade& cascade = waves.cascades[c];
    // Filter on the shortest wave the cascade holds (its band's top, at most its Nyquist wave number): none of
    // its waves aliases once the weight is 0.
    const double shortest_k = std::min(cascade.band_high, pi * cascade.size / cascade.patch_m);
    u.patch_m[c] = float(cascade.patch_m);
    u.eye_patch_x[c] = float(eye.x / cascade.patch_m - std::floor(eye.x / cascade.patch_m));
    u.eye_patch_y[c] = float(eye.y / cascade.patch_m - std::floor(eye.y / cascade.patch_m));
    u.wavelength_m[c] = float(2 * pi / shortest_k);
    u.resolved_along[c] = float(waves.resolved_slope_variance_wind[c].x);
    u.resolved_across[c] = float(waves.resolved_slope_variance_wind[c].y);
  }

  if (frame.haze_turbidity > 0.0) {
    for (int c = 0; c < 3; ++c) {
      u.haze_rayleigh[c] = float(glsl::haze_rayleigh_coefficient(sky::kHazeRgbNm[c]));
      u.haze_aerosol[c] = float(glsl::haze_aerosol_coefficient(sky::kHazeRgbNm[c], frame.haze_turbidity));
    }
  }
  u.underlay = 0.0f;
  u.underlay_depth = 0.0f;
  u.pre_exposure = float(frame.pre_exposure);
  u.haze_rayleigh.w = float(glsl::HAZE_RAYLEIGH_SCALE_HEIGHT_M);
  u.haze_aerosol.w = float(glsl::HAZE_AEROSOL_SCALE_HEIGHT_M);

  // The undisplaced sea: no crest rises over the grid's bottom edge.
  const GridLayout coarse = grid_layout(camera, width, height, frame.grid_cell_px * kUnderlayCellFactor, sea_horizon,
                                        0.0, table.settings.observer_height_m);
  setup.underlay = u;
  setup.underlay.grid_size = {float(coarse.columns), float(coarse.rows)};
  setup.underlay.grid_cell_angle = float(coarse.cell_angle);
  setup.underlay.grid_origin_uv = {float(coarse.u0), float(coarse.v0)};
  setup.underlay.grid_step_uv = {float(coarse.du), float(coarse.dv)};
  setup.underlay.underlay = 1.0f;
  setup.underlay.underlay_depth = frame.reversed_z ? 1e-30f : std::nextafter(1.0f, 0.0f);
  setup.underlay_vertices = coarse.rows > 1 ? (coarse.columns - 1) * (coarse.rows - 1) * 6 : 0;
  return setup;
}

}  // namespace morgana::ocean::detail
