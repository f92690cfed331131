#pragma once
// The wave field a scene's `ocean` block describes: what the frame's OceanWaves uploads and what a host's
// ocean::SurfaceQuery needs to float objects on the very sea the frame draws.
#include "morgana/engine/export.hpp"
#include "morgana/ocean/ocean_waves.hpp"
#include <string>

#include "morgana/scene/scene.hpp"

namespace morgana::scene {

// The spectrum of the sea (what the quality preset leaves alone).
MORGANA_API ocean::SpectrumParams wave_spectrum(const Ocean& sea);
// Half the significant wave height of the sea (0 without an ocean or wind): an eye lower than this is among the
// crests, which the projected grid does not handle.
MORGANA_API double lowest_eye_height_m(const Ocean& sea);
// What is wrong with an eye height against the lowest ("" if nothing): the message names the wave height.
MORGANA_API std::string eye_among_the_crests(double eye_height_m, double lowest_m, double wind_speed_mps);

// `sea` with its quality preset applied (with_quality, Renderer::drawn_scene); Error when it is not.
MORGANA_API ocean::OceanWavesSettings waves_settings(const Ocean& sea);

}  // namespace morgana::scene
