#pragma once
// Host mirrors of the sun shaders' blocks (shaders/common/sun_image.glsl, shaders/sun/*.frag).
#include <algorithm>
#include <cstddef>
#include <glm/vec4.hpp>
#include <glm/ext/vector_int4.hpp>
#include <vector>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/camera.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sun/sun_bands.hpp"

namespace morgana::sun {

inline constexpr int kMaxBands = 24;  // SUN_MAX_BANDS

struct SunBandStd140 {
  glm::vec4 rgb_optical_depth, limb012_row, limb345, bennett;
};
struct SunTableStd140 {
  glm::vec4 axis_start, axis_step, axis_first_texel, axis_end, observer;
  SunBandStd140 bands[kMaxBands];
};
static_assert(sizeof(SunTableStd140) == 80 + 64 * kMaxBands);

struct SkyPush {
  CameraGpu camera;
  glm::vec4 sun_direction;  // xy: unit horizontal vector towards the sun
  glm::vec4 sea;  // x: sin(sea horizon of the green band), y: pre-exposure
};
static_assert(sizeof(SkyPush) == 96);

struct SkyDomePush {
  CameraGpu camera;
  glm::vec4 sun;     // xy: unit horizontal vector towards the sun; z: sea horizon (rad); w: its sine
  glm::ivec4 grid;     // DomeGrid: column count, first column, fine columns, first row
  glm::ivec4 windows;  // xyz: DomeGrid::row_windows
  glm::vec4 skirt;     // x: DomeGrid::skirt, y: pre-exposure
};
static_assert(sizeof(SkyDomePush) == 128);  // the push-constant size every Vulkan device has

struct SunDiscGpu {
  float true_altitude, azimuth, angular_radius;  // rad (SunDisc of sun_image.glsl)
};
struct DiscPush {
  CameraGpu camera;
  SunDiscGpu sun;
  float pre_exposure;  // radiance factor; sun_disc.vert's rectangle starts at 80
  glm::vec4 rect;  // u0, v0, u1, v1: the quad sun_disc.vert draws
};
static_assert(sizeof(DiscPush) == 96);

// One band's record, for the shader's float block or the CPU reference's double struct (same member names).
template <class Band>
Band band_gpu(const SunBand& b, const atmosphere::RefractionTable& table) {
  using V = decltype(Band::bennett);
  Band out;
  out.rgb_optical_depth = V(b.rgb_weight.x * b.top_radiance, b.rgb_weight.y * b.top_radiance,
                            b.rgb_weight.z * b.top_radiance, b.optical_depth);
  out.limb012_row = V(b.limb[0], b.limb[1], b.limb[2], static_cast<double>(b.table_row));
  out.limb345 = V(b.limb[3], b.limb[4], b.limb[5], 0.0);
  out.bennett = V(table.bennett_scale[b.table_row], table.air_mass_scale[b.table_row], 0.0, 0.0);
  return out;
}

// The whole block: the table texture's axis (layout of refraction_table.glsl: unused segments start above the
// end, step 1), the observer, the weighted bands.
inline SunTableStd140 table_block(const atmosphere::RefractionTable& table, const std::vector<SunBand>& bands) {
  if (bands.size() > static_cast<std::size_t>(kMaxBands))
    throw InputError("bands: " + std::to_string(bands.size()) + " weighted bands, the sun pass takes at most " +
                     std::to_string(kMaxBands));
  SunTableStd140 block{};
  const auto& segments = table.axis.segments;
  for (int k = 0; k < 4; ++k) {
    const bool used = k < static_cast<int>(segments.size());
    block.axis_start[k] = float(used ? segments[k].start : table.axis.end + 1.0);
    block.axis_step[k] = float(used ? segments[k].step : 1.0);
    block.axis_first_texel[k] = float(used ? segments[k].first_texel : 0.0);
  }
  block.axis_end = glm::vec4(table.axis.end, table.axis.base_count - 1, table.observer_pressure_hpa,
                             table.observer_temperature_c);
  block.observer = glm::vec4(table.settings.observer_height_m, float(bands.size()), 0.0f,
                             table.sea_horizon[green_band(table.bands_nm)]);
  for (std::size_t i = 0; i < bands.size(); ++i) block.bands[i] = band_gpu<SunBandStd140>(bands[i], table);
  return block;
}

}  // namespace morgana::sun
