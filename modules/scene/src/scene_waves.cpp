#include "morgana/scene/scene_waves.hpp"

#include <glm/glm.hpp>

namespace morgana::scene {

ocean::OceanWavesSettings waves_settings(const Ocean& o) {
  ocean::OceanWavesSettings w;
  // JONSWAP beyond the fully developed fetch (g·F/U² = 15776) is the Pierson-Moskowitz sea it grows into.
  const double developed_fetch_km = 15776.0 * o.wind_speed_mps * o.wind_speed_mps / 9.81 / 1000.0;
  const bool jonswap = o.spectrum == "jonswap" && o.fetch_km < developed_fetch_km;
  w.spectrum.kind = jonswap ? ocean::SpectrumKind::jonswap : ocean::SpectrumKind::pierson_moskowitz;
  w.spectrum.wind_speed_mps = o.wind_speed_mps;
  w.spectrum.fetch_km = o.fetch_km;
  w.spectrum.wind_direction_rad = glm::radians(90.0 - o.wind_direction_deg);  // compass -> from +x towards +y
  w.size = o.fft_size;
  w.cascade_count = o.cascades;
  w.seed = o.seed;
  return w;
}

}  // namespace morgana::scene
