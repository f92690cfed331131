#include "morgana/scene/scene_waves.hpp"

#include "morgana/engine/error.hpp"

namespace morgana::scene {

ocean::OceanWavesSettings waves_settings(const Ocean& o) {
  if (o.fft_size == 0 || o.cascades == 0)
    throw Error("waves_settings: the ocean's size and cascades are left to the quality preset: with_quality() first");
  ocean::OceanWavesSettings w;
  w.spectrum = wave_spectrum(o);
  w.size = o.fft_size;
  w.cascade_count = o.cascades;
  w.seed = o.seed;
  return w;
}

}  // namespace morgana::scene
