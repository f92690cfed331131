#pragma once
// The frame assembly: which module adds which pass, decided by the scene ("leave out what a scene does not
// need"). The modules' GPU objects live here across frames; precomputation re-runs only when its inputs change.
#include <memory>
#include <optional>

#include "morgana/atmosphere/profile.hpp"
#include "morgana/atmosphere/table_cache.hpp"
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
  atmosphere::RefractionTableCache tables;
  std::shared_ptr<const atmosphere::RefractionTable> table;
  std::optional<double> last_time_s;  // the previous frame's scene time, for exposure adaptation
};

// Throws InputError naming the first invalid parameter (the JSON parser checks files; this checks scenes built in
// code by a host).
void validate(const Scene& scene);

// The scene's camera in morgana's world frame.
morgana::Camera scene_camera(const Scene& scene);
// The sun's true (unrefracted) position at the scene's time, rad: from the date and place when given.
struct SunPosition {
  double elevation, azimuth;
};
SunPosition sun_position(const Scene& scene);

void build_frame(graph::Graph& g, Executor& executor, FrameModules& modules, const Scene& scene,
                 graph::ImageHandle output, const FrameTarget& target, FrameReport& report);

}  // namespace morgana::scene
