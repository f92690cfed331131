// The built-in profiles. Heights are above the sea surface; lapse rates are -dT/dh (positive = cooling upwards).
// The ducting threshold (a horizontal ray curving with the Earth) is dn/dh = -1/R, which for air near the surface
// is an inversion of about +0.11..0.13 K/m; the numbers below are chosen relative to it.
#include <algorithm>
#include <utility>

#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/error.hpp"

namespace morgana::atmosphere {
namespace {

constexpr double standard_lapse = 0.0065;   // K/m, troposphere
constexpr double tropopause_m = 11000.0;
constexpr double top_m = 90000.0;           // isothermal stratosphere up to 90 km

// A dry profile: the given layers near the sea, then the standard troposphere (to 11 km) and the isothermal
// stratosphere (to 90 km).
Profile dry_profile(const std::string& name, double observer_height_m, std::vector<Layer> near_sea,
                    double sea_level_temperature_c = 10.0) {
  Profile p;
  p.name = name;
  p.sea_level_temperature_c = sea_level_temperature_c;
  p.default_observer_height_m = observer_height_m;
  p.layers = std::move(near_sea);
  p.layers.push_back({tropopause_m, standard_lapse, 0.0});
  p.layers.push_back({top_m, 0.0, 0.0});
  return p;
}

// The conditions of Bennett's formula: dry air, 1010 hPa and 10 degC at sea level, 6.5 K/km to 11 km.
Profile standard() { return dry_profile("standard", 0.0, {}); }

// Seed Fig. 3.3 (inferior mirage, the omega sun): the standard profile above 6.5 m; going down, the temperature
// rises by 0.4 K/m between 6.5 m and 5.5 m and by 1.3 K/m below 5.5 m (continuous at both heights). The sea-level
// temperature follows: 10 - 0.0065*6.5 + 0.4*1 + 1.3*5.5 = 17.50775 degC. Observer at 5 m.
Profile thesis_inferior() {
  return dry_profile("thesis-inferior", 5.0, {{5.5, 1.3, 0.0}, {6.5, 0.4, 0.0}},
                     10.0 - standard_lapse * 6.5 + 0.4 * 1.0 + 1.3 * 5.5);
}

// Young's mock mirage: a thin inversion just below the ducting threshold a little below the eye. Rays that reach
// it nearly horizontally run along it for a long way and are bent much more than their neighbours, so the
// transfer curve turns back twice (two folds) and the setting sun is cut into slices. Standard lapse to 20 m,
// +0.10 K/m from 20 m to 30 m (1 K warmer at the top), standard above; observer at 32 m.
Profile mock_mirage() { return dry_profile("mock-mirage", 32.0, {{20.0, standard_lapse, 0.0}, {30.0, -0.10, 0.0}}); }

// An elevated duct: standard lapse to 50 m, an inversion of +0.5 K/m (about four times the ducting threshold)
// from 50 m to 70 m (10 K warmer at the top, a strong marine inversion), standard above; observer at 55 m, inside
// the duct, so rays within roughly 10' of the horizontal are trapped.
Profile duct() { return dry_profile("duct", 55.0, {{50.0, standard_lapse, 0.0}, {70.0, -0.5, 0.0}}); }

}  // namespace

std::vector<std::string> builtin_profile_names() { return {"standard", "thesis-inferior", "mock-mirage", "duct"}; }

Profile builtin_profile(const std::string& name) {
  if (name == "standard") return standard();
  if (name == "thesis-inferior") return thesis_inferior();
  if (name == "mock-mirage") return mock_mirage();
  if (name == "duct") return duct();
  throw InputError("profile '" + name + "' is not a built-in profile (standard, thesis-inferior, mock-mirage, duct)");
}

Profile load_profile(const std::string& name_or_path) {
  const auto names = builtin_profile_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) return builtin_profile(name_or_path);
  return load_profile_file(name_or_path);
}

}  // namespace morgana::atmosphere
