#include "morgana/scene/sea_state.hpp"

#include <glm/glm.hpp>
#include <sstream>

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

double significant_wave_height_m(const Ocean& sea) {
  if (!sea.enabled || sea.wind_speed_mps == 0.0) return 0.0;
  return ocean::Spectrum(wave_spectrum(sea)).significant_wave_height_m();
}

double lowest_eye_height_m(double significant_wave_height_m) { return 0.5 * significant_wave_height_m; }

double lowest_eye_height_m(const Ocean& sea) { return lowest_eye_height_m(significant_wave_height_m(sea)); }

std::string eye_among_the_crests(double eye_height_m, double lowest_m, double wind_speed_mps) {
  if (eye_height_m >= lowest_m) return {};
  std::ostringstream message;
  message << eye_height_m << " m is below half the significant wave height (Hs " << 2.0 * lowest_m
          << " m at ocean.wind_speed_mps " << wind_speed_mps
          << "): views among the crests are not handled; the eye must be at least " << lowest_m
          << " m above the mean sea";
  return message.str();
}

}  // namespace morgana::scene
