#pragma once
// The sea surface pass: a projected grid displaced by the wave cascades, following the refracted rays
// down to a curved sea that meets the sky at the refraction table's sea horizon, lit by the sun (Gaussian-slope
// BRDF integrated over the refracted sun's image: mirage-shaped glitter), the sky (mean Fresnel x filtered sky
// texture) and the water body, with whitecaps. [Zhang 2015] §3.3, eqs. 3.8-3.18; formulas in
// shaders/common/ocean_brdf.glsl (shared with the CPU tests). See modules/ocean/README.md.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <optional>
#include <glm/vec3.hpp>
#include <tuple>
#include <vector>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/camera.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/ocean/ocean_waves.hpp"
#include "morgana/ocean/surface_light.hpp"

namespace morgana::ocean {

inline constexpr VkFormat kSurfaceColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kSurfaceDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr VkFormat kFoamFormat = VK_FORMAT_R8_UNORM;  // the foam AOV: whitecap coverage 0..1

struct SurfaceFrame {
  // The view. Its height (position.z) must be the refraction table's observer height (within 5%,
  // atmosphere::kNearbyEyeHeight): the table's rays start there.
  CameraGpu camera{};
  // The camera's position in double (the waves' phase far from the origin); none: camera.position.
  std::optional<glm::dvec3> eye_position;
  glm::dvec3 sun_direction{0.0, 0.0, 1.0};  // true (unrefracted) direction to the sun's centre, unit
  SunLight sun;                             // sun_light(turbidity, sun elevation)
  glm::dvec3 sky_irradiance{0.0};           // sky_irradiance(cooked sky)
  // Water-body reflectance: L_sea = sea_colour x E_sky / pi (eq. 3.18); Bruneton 2010's (10, 40, 120)/255 x 0.1.
  glm::dvec3 sea_colour{10.0 / 2550.0, 40.0 / 2550.0, 120.0 / 2550.0};
  double foam_albedo = 0.6;        // [0, 1]
  // Haze between the eye and the sea (aerial perspective, common/aerial_perspective.glsl): the sky's turbidity,
  // [1, 10]; 0: none. The far sea fades into the horizon's sky.
  double haze_turbidity = 0.0;
  double pre_exposure = 1.0;  // every radiance written is multiplied by it (Renderer::pre_exposure), (0, 1]
  // Waves break where the Jacobian of the choppy map falls below this, [-1, 1] (whitecaps.hpp calibrates it to the
  // observed whitecap coverage of the wind).
  double foam_jacobian = 0.3;
  double choppiness = 1.0;         // the waves' lambda (OceanWavesSettings), for the Jacobian's spread, [0, 4]
  double grid_cell_px = 8.0;       // quality: grid cell size in pixels, [2, 64] (8 px: ~18k triangles at 720p)
  // The sea's significant wave height (m, >= 0): the grid reaches below the screen by what a crest can rise there.
  double wave_height_m = 0.0;
  // Quality: shade every pixel (the per-pixel normal resolves waves down to the pixel) or every grid vertex (waves
  // between the pixel and the cell go into the BRDF variance; ~25x cheaper at 6 px cells: the lavapipe setting).
  bool per_pixel_shading = false;
  // The shading's sky lookups across the slope lobe (ocean_sky_tap), [1, 16]; 1: the mirror direction alone.
  std::uint32_t sky_taps = 1;
  // The depth buffer's convention (Camera::depth_projection, Camera::reversed_z), and whether it already holds the
  // host's opaque geometry (loaded and tested against; else cleared to the far value).
  glm::dvec2 depth_projection{1.0, -0.05};
  bool reversed_z = false;
  bool depth_holds_host_geometry = false;
};

struct SurfaceOutputs {
  graph::ImageHandle hdr;    // the target with the sea drawn (alpha 0 on sea pixels, untouched elsewhere)
  graph::ImageHandle depth;  // D32 in the frame's convention: the sea's depth, the far value (or the host's) elsewhere
  graph::ImageHandle foam;   // the foam AOV when asked for: whitecap coverage on sea pixels, 0 elsewhere
  std::uint32_t triangles = 0;
  double sea_horizon = 0.0;  // rad: the apparent altitude where this sea meets the sky (the band nearest 549 nm)
};

class MORGANA_API OceanSurfacePass : NonCopyable {
 public:
  explicit OceanSurfacePass(Context& ctx);
  ~OceanSurfacePass();

  // Declares "ocean surface" (graphics): reads waves.field (vertex + fragment), sky_texture (fragment, with
  // sky_sampler: SkyTexturePass::sampler()), refraction_table (the GPU copy of `table`, RefractionTableGpu::add;
  // any profile, its row nearest 549 nm is used), loads hdr_target (RGBA16F, linear radiance in the sky model's
  // units) and clears + writes depth (kSurfaceDepthFormat, same size); with `foam` (kFoamFormat, same size) it
  // clears it and writes the whitecap coverage of every sea pixel. Its uniforms go through the staging ring.
  // With per-vertex shading and a sea on screen, "ocean grid lighting" (compute) comes first: it reads the same
  // images, places and shades every grid vertex into a transient buffer, and the draw reads that.
  // Throws InputError for frame values out of range or a camera height that is not the table's observer height.
  // Makes the pipelines a shading draws with (its own, the per-pixel underlay's, and the lighting pass's) ahead of
  // the first add() that uses them (add() makes them otherwise).
  void prepare(bool per_pixel_shading, std::uint32_t sky_taps = 1);

  SurfaceOutputs add(graph::Graph& graph, Executor& executor, const OceanWavesOutputs& waves,
                     graph::ImageHandle refraction_table,
                     graph::ImageHandle sky_texture, VkSampler sky_sampler, const atmosphere::RefractionTable& table,
                     graph::ImageHandle hdr_target, graph::ImageHandle depth, const SurfaceFrame& frame,
                     graph::ImageHandle foam = {});

 private:
  const Pipeline& pipeline(bool per_pixel_shading, bool foam_aov, std::uint32_t sky_taps);
  const Pipeline& lighting_pipeline(std::uint32_t sky_taps);  // the per-vertex shading's compute pass
  void ensure_indices(std::uint32_t columns, std::uint32_t rows);
  graph::BufferHandle import_indices(graph::Graph& graph, Executor& executor);

  Context& ctx_;
  std::map<std::tuple<bool, bool, std::uint32_t>, Pipeline> pipelines_;  // (per-pixel, foam AOV, sky taps)
  std::map<std::uint32_t, Pipeline> lighting_pipelines_;                   // by sky taps
  VkSampler field_sampler_ = VK_NULL_HANDLE;
  VkSampler table_sampler_ = VK_NULL_HANDLE;
  // The grid's triangles: rebuilt when the grid's columns change (a new target size), uploaded by the next frame's
  // graph; the buffer they replace goes once the frames that read it have completed.
  Buffer indices_;
  std::vector<std::uint32_t> pending_indices_;
  std::uint32_t index_columns_ = 0, index_rows_ = 0;
};

}  // namespace morgana::ocean
