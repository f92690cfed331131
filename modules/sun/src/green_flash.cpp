#include "morgana/sun/green_flash.hpp"

#include <algorithm>
#include <cmath>

#include "morgana/engine/error.hpp"

namespace morgana::sun {
namespace {

// The table interpolates linearly between same-status samples, so the lowest escaped true altitude is a sample's.
BandLastLight last_light(const atmosphere::RefractionTable& table, std::size_t band) {
  BandLastLight out{table.bands_nm[band], INFINITY, 0.0};
  for (int i = 0; i < table.axis.samples(band); ++i) {
    const atmosphere::TableSample& s = table.sample(band, i);
    if (s.status == atmosphere::RayStatus::escaped && s.true_altitude < out.lowest_true_altitude)
      out.lowest_true_altitude = s.true_altitude, out.apparent_altitude = table.axis.apparent(band, i);
  }
  if (!std::isfinite(out.lowest_true_altitude))
    throw InputError("refraction table band " + std::to_string(table.bands_nm[band]) + " nm: no ray escapes");
  return out;
}

}  // namespace

GreenFlash measure_green_flash(const atmosphere::RefractionTable& table, double solar_radius,
                               double descent_rate_deg_per_min) {
  require_range("descent_rate_deg_per_min", descent_rate_deg_per_min, 1e-6, 1.0);
  GreenFlash g;
  for (std::size_t b = 0; b < table.bands_nm.size(); ++b) g.bands.push_back(last_light(table, b));
  const std::size_t red = table.nearest_band(612.0), green = table.green_band();
  g.red_nm = table.bands_nm[red], g.green_nm = table.bands_nm[green];
  const double red_limit = g.bands[red].lowest_true_altitude, green_limit = g.bands[green].lowest_true_altitude;
  g.true_extent = std::max(0.0, red_limit - green_limit);
  g.duration_s = g.true_extent / (descent_rate_deg_per_min * M_PI / 180.0 / 60.0);
  // The upper limb just at the red band's last light: what the green band still images of the disc.
  for (const auto& interval : table.apparent_intervals_imaging(green, red_limit - 2.0 * solar_radius, red_limit))
    g.sliver_height += interval[1] - interval[0];
  return g;
}

}  // namespace morgana::sun
