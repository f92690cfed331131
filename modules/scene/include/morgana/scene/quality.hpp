#pragma once
// Quality presets (the scene key `quality`): one name for the settings the picture's cost and fidelity hang on —
// the wave field (FFT size, cascades), the sea's grid and shading, the sky lookup. Precedence: a setting the
// scene gives explicitly (a non-zero `ocean.fft_size`, an `ocean.shading` other than "preset", ...) beats the
// preset; a host's or the command line's `--quality` beats the scene's `quality` by setting it.
#include <cstdint>
#include <string>

#include "morgana/engine/export.hpp"
#include "morgana/scene/scene.hpp"

namespace morgana {
class Context;
}

namespace morgana::scene {

enum class Quality {
  low,        // CPU rasterisers, CI: 128² x 2 cascades, 10 px cells shaded per vertex, 4 sky taps, dome sky
  high,       // a desktop GPU at 60 fps: 256² x 4 cascades, 6 px cells shaded per pixel, 4 sky taps
  reference,  // every approximation off that the passes offer: 512² x 4, 2 px cells per pixel, 16 sky taps,
              // per-pixel sky
};

// Pictures under kMinimumGridRows x the preset's cell (the scene's height) get finer cells, down to 2 px.
inline constexpr double kMinimumGridRows = 36.0;

// The values a preset gives the settings a scene leaves to it.
struct QualitySettings {
  uint32_t fft_size;
  uint32_t cascades;
  double grid_cell_px;
  std::string ocean_shading;  // "vertex" | "pixel"
  uint32_t sky_taps;          // the reflected sky's lookups per shading point (ocean_sky_tap)
  std::string sky_shading;    // "automatic" | "dome" | "per-pixel"
};

MORGANA_API QualitySettings quality_settings(Quality q);
MORGANA_API const char* quality_name(Quality q);
// What `auto` means on a device: low on a CPU rasteriser (lavapipe), high on a GPU.
MORGANA_API Quality device_quality(const Context& ctx);
// The preset a scene asks for: its `quality` ("auto" or absent: `automatic`). InputError for an unknown name.
MORGANA_API Quality scene_quality(const Scene& scene, Quality automatic);
// The scene with every setting it leaves to the preset filled in from `q` (what the renderer draws).
MORGANA_API Scene with_quality(const Scene& scene, Quality q);

}  // namespace morgana::scene
