#pragma once
// The frame assembly: which module adds which pass, decided by the scene ("leave out what a scene does not
// need"). The modules' GPU objects live here across frames; precomputation re-runs only when its inputs change.
#include <memory>
#include <optional>

#include "morgana/atmosphere/profile.hpp"
#include "morgana/atmosphere/refraction_table_gpu.hpp"
#include "morgana/atmosphere/table_library.hpp"
#include "morgana/engine/camera.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/ocean/ocean_surface_pass.hpp"
#include "morgana/ocean/ocean_waves.hpp"
#include "morgana/scene/renderer.hpp"
#include "morgana/sky/sky_texture_cache.hpp"
#include "morgana/sky/sky_texture_pass.hpp"
#include "morgana/sun/sun_pass.hpp"
#include "morgana/tonemap/tonemapper.hpp"

namespace morgana::scene {

struct FrameModules {
  explicit FrameModules(Context& ctx);
  Context& ctx;
  sky::SkyTexturePass sky;
  sky::SkyTextureCache sky_texture;  // rewritten only when the cooked sky changes
  sun::SunPass sun;
  ocean::OceanWaves waves;
  ocean::OceanSurfacePass surface;
  tonemap::Tonemapper tonemapper;
  atmosphere::TableLibrary tables;       // by eye height, built on a worker thread when asked to
  atmosphere::RefractionTableGpu tables_gpu;  // their GPU copies, shared by the sun and the ocean
  std::shared_ptr<const atmosphere::RefractionTable> table;  // the last frame's
  std::optional<double> last_time_s;  // the previous frame's scene time, for exposure adaptation
};

// Throws InputError naming the first invalid parameter (the JSON parser checks files; this checks scenes built in
// code by a host).
void validate(const Scene& scene);

// What set_scene() resolves once, so that record() reads no file and parses nothing.
struct PreparedScene {
  std::string profile_name;
  atmosphere::Profile profile;
  atmosphere::TableSettings table_settings;  // all but the observer height
  ocean::SpectrumParams wave_spectrum;       // the sea's (0 m/s with no ocean)
  double significant_wave_height_m = 0.0;    // Hs: the grid reaches below the screen by what a crest can rise
  double lowest_eye_height_m = 0.0;          // Hs/2: eyes lower are among the crests (refused)
  // The factor the frame's radiance is written to the HDR target with (Renderer::pre_exposure): 1, or less when the
  // sun's disc would come within a factor 2 of RGBA16F's largest value (65504), so that it never clips.
  double pre_exposure = 1.0;
};
// validate() plus everything a scene names: the date, the profile (file or built-in, read unless `previous`
// already holds it), the enums.
PreparedScene prepare(const Scene& scene, const PreparedScene* previous = nullptr);

// The host's target as a graph import.
graph::ImageHandle import_target(graph::Graph& g, const FrameTarget& target);

// The sun's true (unrefracted) position at the scene's time, rad: from the date and place when given.
struct SunPosition {
  double elevation, azimuth;
};
SunPosition sun_position(const Scene& scene);

// The camera of one view: the host's (validated; its pixel height set to the target's) or the scene's at the
// target's size.
// InputError for an eye lower than half the significant wave height above the mean sea.
morgana::Camera view_camera(const Scene& scene, const PreparedScene& prepared, VkExtent2D extent,
                            const std::optional<morgana::Camera>& host);

// The scene half's images: linear HDR colour and depth (transients, or the host's imported).
struct SceneImages {
  graph::ImageHandle hdr, depth;
  graph::ImageHandle foam;     // the foam AOV, when the host asked for it
  bool depth_wanted = false;  // the host reads the depth: written even without a sea
  bool host_geometry = false;  // hdr and depth hold the host's opaque geometry: tested against, kept
};
SceneImages transient_scene_images(graph::Graph& g, VkExtent2D extent);
// Sky, sun and sea for `camera` into the images; returns their handles after the scene's passes.
SceneImages build_scene(graph::Graph& g, Executor& executor, FrameModules& modules, const Scene& scene,
                        const PreparedScene& prepared,
                        const std::shared_ptr<const atmosphere::RefractionTable>& table,
                        const morgana::Camera& camera, SceneImages images, FrameReport& report);
// Exposure and tone mapping of `hdr` into the host's target (or the linear copy of an HDR target).
void build_display(graph::Graph& g, Executor& executor, FrameModules& modules, const Scene& scene,
                   const PreparedScene& prepared,
                   graph::ImageHandle hdr, graph::ImageHandle output, const FrameTarget& target);

}  // namespace morgana::scene
