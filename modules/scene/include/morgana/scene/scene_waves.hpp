#pragma once
// The wave field a scene's `ocean` block describes: what the frame's OceanWaves uploads and what a host's
// ocean::SurfaceQuery needs to float objects on the very sea the frame draws.
#include "morgana/engine/export.hpp"
#include "morgana/ocean/ocean_waves.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/scene/sea_state.hpp"

namespace morgana::scene {

// `sea` with its quality preset applied (with_quality, Renderer::drawn_scene); Error when it is not.
MORGANA_API ocean::OceanWavesSettings waves_settings(const Ocean& sea);

}  // namespace morgana::scene
