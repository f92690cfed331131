#include "morgana/scene/quality.hpp"

#include <algorithm>

#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"

namespace morgana::scene {

QualitySettings quality_settings(Quality q) {
  switch (q) {
    case Quality::low: return {128, 2, 10.0, "vertex", 4, "automatic"};
    case Quality::high: return {256, 4, 6.0, "pixel", 4, "automatic"};
    case Quality::reference: return {512, 4, 2.0, "pixel", 16, "per-pixel"};
  }
  throw Error("quality_settings: unknown preset");
}

constexpr Quality kQualities[] = {Quality::low, Quality::high, Quality::reference};
constexpr const char* kQualityNames[] = {"low", "high", "reference"};  // in kQualities' order

const char* quality_name(Quality q) { return kQualityNames[static_cast<int>(q)]; }

Quality device_quality(const Context& ctx) {
  return ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? Quality::low : Quality::high;
}

Quality scene_quality(const Scene& scene, Quality automatic) {
  const std::string name = scene.quality.value_or("auto");
  if (name == "auto") return automatic;
  for (Quality q : kQualities)
    if (name == quality_name(q)) return q;
  throw InputError("quality: \"" + name + "\" is not one of auto, low, high, reference");
}

Scene with_quality(const Scene& scene, Quality q) {
  const QualitySettings preset = quality_settings(q);
  Scene s = scene;
  if (s.ocean.fft_size == 0) s.ocean.fft_size = preset.fft_size;
  if (s.ocean.cascades == 0) s.ocean.cascades = preset.cascades;
  // Small pictures keep at least kMinimumGridRows grid rows: a 10 px cell would span a quarter of a 36-row image.
  if (s.ocean.grid_cell_px == 0.0)
    s.ocean.grid_cell_px = std::clamp(double(s.height) / kMinimumGridRows, 2.0, preset.grid_cell_px);
  if (s.ocean.shading == "preset") s.ocean.shading = preset.ocean_shading;
  if (s.ocean.sky_taps == 0) s.ocean.sky_taps = preset.sky_taps;
  if (s.sky.shading == "preset") s.sky.shading = preset.sky_shading;
  s.quality = quality_name(q);
  return s;
}

}  // namespace morgana::scene
