#include "morgana/scene/scene_waves.hpp"

#include <glm/glm.hpp>

#include "morgana/engine/error.hpp"

namespace morgana::scene {

ocean::SpectrumParams wave_spectrum(const Ocean& o) {
  ocean::SpectrumParams p;
  // JONSWAP beyond the fully developed fetch (g·F/U² = 15776) is the Pierson-Moskowitz sea it grows into.
  const double developed_fetch_km = 15776.0 * o.wind_speed_mps * o.wind_speed_mps / 9.81 / 1000.0;
  const bool jonswap = o.spectrum == "jonswap" && o.fetch_km < developed_fetch_km;
  p.kind = jonswap ? ocean::SpectrumKind::jonswap : ocean::SpectrumKind::pierson_moskowitz;
  p.wind_speed_mps = o.wind_speed_mps;
  p.fetch_km = o.fetch_km;
  p.wind_direction_rad = glm::radians(90.0 - o.wind_direction_deg);  // compass -> from +x towards +y
  return p;
}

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
