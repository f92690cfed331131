#pragma once
// `morgana report quality`: each quality preset's error against `reference` over the named scenes, its frame time,
// and its flicker (temporal shimmer of the sea just below the horizon) against reference's.
#include <string>

#include "morgana/engine/context.hpp"
#include "report/sweep.hpp"

namespace morgana::report {

// Writes into out_dir: quality.csv (header preset,error,ms; error = mean relative luminance error against
// `reference` on the preset's own wave field, averaged over the named scenes; ms = mean of the scenes' median frame
// times) and quality.png; quality_scenes.csv (scene,preset,error,ms); quality_flicker.csv
// (preset,band,flicker,flicker_over_reference: the mean frame-to-frame change of luminance, relative to the band's
// mean, of the sea pixels in bands of apparent altitude below the sea horizon, over a 30 fps sequence of the
// default scene, and its ratio to the same sequence at `reference` on the same waves).
// Full: 320x180, 3 frames per scene, 16 frames of flicker. Sweep::quick: 64x36, the default and storm scenes,
// 1 frame each, 4 frames of flicker.
void quality(Context& ctx, const std::string& out_dir, Sweep sweep);

}  // namespace morgana::report
