#include "controls.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "morgana/scene/scene_schema.hpp"

namespace morgana::demo {

namespace {
// The atmosphere profiles the P key cycles through, in this order (M cycles the scene table's tone mappers).
const std::vector<std::string> kProfiles = {"standard", "thesis-inferior", "mock-mirage", "duct"};

std::string next_in_cycle(const std::vector<std::string>& names, const std::string& current) {
  const auto it = std::find(names.begin(), names.end(), current);
  // A name outside the cycle (e.g. a profile file) goes to the first entry.
  return it == names.end() || it + 1 == names.end() ? names.front() : *(it + 1);
}

// value += step within the scene table's range of `key`; a step past a limit stops there and the message says so.
std::string step(const char* name, double& value, double delta, std::string_view key, const char* unit) {
  const scene::SceneField& field = scene::scene_field(key);
  const double lo = field.min, hi = field.max;
  const double wanted = value + delta;
  value = std::clamp(wanted, lo, hi);
  char line[96];
  std::snprintf(line, sizeof line, "%s %.2f%s%s", name, value, unit,
                wanted > hi ? " (maximum)" : wanted < lo ? " (minimum)" : "");
  return line;
}
}  // namespace

std::string apply(const KeyPress& press, scene::Scene& s) {
  const double sign = press.shift ? -1.0 : 1.0;
  switch (press.key) {
    case Key::sun_up:
    case Key::sun_down: {
      // The keys move the true elevation directly, so a scene given by date and place switches to it.
      std::string note;
      if (s.sun.date_utc) {
        s.sun.date_utc.reset();
        note = " (date and place replaced by the true elevation)";
      }
      const double degrees = (press.shift ? 1.0 : 0.1) * (press.key == Key::sun_up ? 1.0 : -1.0);
      return step("sun elevation", s.sun.elevation_deg, degrees, "sun.elevation_deg", "°") + note;
    }
    case Key::turbidity: return step("turbidity", s.sky.turbidity, 0.5 * sign, "sky.turbidity", "");
    case Key::wind: return step("wind", s.ocean.wind_speed_mps, 1.0 * sign, "ocean.wind_speed_mps", " m/s");
    case Key::exposure: return step("exposure", s.tonemap.ev, 0.5 * sign, "tonemap.ev", " EV");
    case Key::profile:
      s.atmosphere.profile = next_in_cycle(kProfiles, s.atmosphere.profile);
      return "profile " + s.atmosphere.profile;
    case Key::tonemapper:
      s.tonemap.op = next_in_cycle(scene::scene_field("tonemap.operator").choices, s.tonemap.op);
      return "tone mapper " + s.tonemap.op;
    case Key::auto_exposure:
      s.tonemap.auto_exposure = !s.tonemap.auto_exposure;
      return s.tonemap.auto_exposure ? "auto exposure on (E adds compensation)" : "auto exposure off (manual EV)";
    case Key::screenshot:
    case Key::panel:
    case Key::quit: break;
  }
  return {};
}

const char* key_help() {
  return "keys:\n"
         "  Up / Down        sun elevation +/- 0.1 deg (with Shift: 1 deg)\n"
         "  T / Shift+T      turbidity +/- 0.5   [1, 10]\n"
         "  P                atmosphere profile: standard, thesis-inferior, mock-mirage, duct\n"
         "  W / Shift+W      wind +/- 1 m/s      [0, 40]\n"
         "  M                tone mapper: the scene table's operators in turn\n"
         "  E / Shift+E      exposure +/- 0.5 EV [-20, 20]\n"
         "  A                auto exposure on/off\n"
         "  S or F12         screenshot (PNG of the tone-mapped frame, in the current folder)\n"
         "  H                hide / show the panel (every scene key, GPU times, PNG and EXR captures)\n"
         "  Esc              quit\n";
}

}  // namespace morgana::demo
