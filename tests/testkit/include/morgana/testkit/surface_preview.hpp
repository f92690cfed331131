#pragma once
// The sea rendered alone, headless (golden tests, `morgana bench ocean`, tools): sky texture + waves + a simple
// background (sky texture and the refracted sun's image, shaders/ocean/ocean_preview_sky.frag) + the surface
// pass, read back as linear RGBA. The frame's real sky and sun passes belong to the sky and sun modules.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "morgana/engine/camera.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/timing.hpp"
#include "morgana/ocean/ocean_surface_pass.hpp"

namespace morgana::ocean {

struct SurfacePreviewSettings {
  std::uint32_t width = 256, height = 144;
  Camera camera;                 // camera.position.z = observer height (m); aspect/height_px set from the size
  double sun_elevation_deg = 30;  // true, [-90, 90]
  double sun_azimuth_deg = 180;   // clockwise from north
  double turbidity = 3, albedo = 0.1;
  std::string profile = "standard";  // atmosphere::load_profile: a built-in name or a JSON file
  OceanWavesSettings waves;
  double time_s = 0;
  SurfaceFrame surface;           // its camera, sun and sky fields are filled in by render()
};

struct SurfacePreviewImage {
  std::uint32_t width = 0, height = 0;
  std::vector<float> rgba;      // linear, row 0 at the top
  std::vector<PassTime> times;  // per pass, when a timer was given
  std::uint32_t triangles = 0;
  glm::dvec3 sky_irradiance{0.0};
};

class SurfacePreview : NonCopyable {
 public:
  explicit SurfacePreview(Context& ctx);
  ~SurfacePreview();

  // Renders one frame (submit and wait). With `timer`, every pass is timed.
  SurfacePreviewImage render(const SurfacePreviewSettings& settings, GpuTimer* timer = nullptr);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace morgana::ocean
