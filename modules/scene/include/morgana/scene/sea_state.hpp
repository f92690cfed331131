#pragma once
// The sea state a scene's `ocean` block describes, apart from its wave field (scene_waves.hpp): the spectrum, and
// how low an eye may be above it. Needs no GPU headers: the scene reader checks files with it.
#include <string>

#include "morgana/engine/export.hpp"
#include "morgana/ocean/spectrum.hpp"
#include "morgana/scene/scene.hpp"

namespace morgana::scene {

// The spectrum of the sea (what the quality preset leaves alone).
MORGANA_API ocean::SpectrumParams wave_spectrum(const Ocean& sea);
// The significant wave height Hs of the sea (m; 0 without an ocean or wind).
MORGANA_API double significant_wave_height_m(const Ocean& sea);
// Half of Hs: an eye lower than this is among the crests, which the projected grid does not handle.
MORGANA_API double lowest_eye_height_m(double significant_wave_height_m);
MORGANA_API double lowest_eye_height_m(const Ocean& sea);  // of the sea's Hs
// What is wrong with an eye height against the lowest ("" if nothing): the message names the wave height.
MORGANA_API std::string eye_among_the_crests(double eye_height_m, double lowest_m, double wind_speed_mps);

}  // namespace morgana::scene
