// The built-in scenes, as JSON so they pass through the same parser and checks as users' files.
// Mirages are arcminutes tall: the mirage scenes use a telephoto field of view (1 px ≈ 0.1-0.3').
// The quality settings (wave field, grid, shading) are left to the `quality` preset (quality.hpp).
#include <map>

#include "morgana/engine/error.hpp"
#include "morgana/scene/scene.hpp"

namespace morgana::scene {

namespace {
const std::map<std::string, const char*>& builtins() {
  static const std::map<std::string, const char*> scenes = {
      {"default", R"({"name": "default",
        "sun": {"elevation_deg": -0.45, "azimuth_deg": 270},
        "sky": {"turbidity": 3, "albedo": 0.1},
        "atmosphere": {"profile": "standard"},
        "ocean": {"wind_speed_mps": 7, "wind_direction_deg": 250, "fetch_km": 50},
        "camera": {"height_m": 10, "yaw_deg": 270, "pitch_deg": 2, "fov_deg": 20},
        "tonemap": {"ev": 1.0}})"},
      {"noon", R"({"name": "noon",
        "sun": {"elevation_deg": 60, "azimuth_deg": 180},
        "sky": {"turbidity": 2.5, "albedo": 0.1},
        "ocean": {"wind_speed_mps": 3},
        "camera": {"height_m": 10, "yaw_deg": 180, "pitch_deg": 5, "fov_deg": 60}})"},
      {"omega", R"({"name": "omega",
        "sun": {"elevation_deg": -0.55, "azimuth_deg": 270},
        "atmosphere": {"profile": "thesis-inferior"},
        "ocean": {"wind_speed_mps": 4},
        "camera": {"height_m": 5, "yaw_deg": 270, "pitch_deg": -0.1, "fov_deg": 2.5}})"},
      {"mock", R"({"name": "mock",
        "sun": {"elevation_deg": -0.1, "azimuth_deg": 270},
        "atmosphere": {"profile": "mock-mirage"},
        "ocean": {"wind_speed_mps": 3},
        "camera": {"height_m": 10, "yaw_deg": 270, "pitch_deg": 0.1, "fov_deg": 2.5}})"},
      {"duct", R"({"name": "duct",
        "sun": {"elevation_deg": -0.3, "azimuth_deg": 270},
        "atmosphere": {"profile": "duct"},
        "ocean": {"wind_speed_mps": 3},
        "camera": {"height_m": 10, "yaw_deg": 270, "pitch_deg": 0.0, "fov_deg": 2.5}})"},
      {"green-flash", R"({"name": "green-flash",
        "sun": {"elevation_deg": -0.7253, "azimuth_deg": 270},
        "sky": {"turbidity": 2},
        "atmosphere": {"profile": "thesis-inferior"},
        "ocean": {"wind_speed_mps": 3},
        "camera": {"height_m": 5, "yaw_deg": 270, "pitch_deg": -0.01, "fov_deg": 0.5}})"},
      {"storm", R"({"name": "storm",
        "sun": {"elevation_deg": 8, "azimuth_deg": 250},
        "sky": {"turbidity": 7, "albedo": 0.2},
        "ocean": {"wind_speed_mps": 22, "wind_direction_deg": 200},
        "camera": {"height_m": 15, "yaw_deg": 250, "pitch_deg": -2, "fov_deg": 60}})"},
      {"twilight", R"({"name": "twilight",
        "sun": {"elevation_deg": -4, "azimuth_deg": 270},
        "ocean": {"wind_speed_mps": 5},
        "camera": {"height_m": 10, "yaw_deg": 270, "pitch_deg": 5, "fov_deg": 60}})"},
  };
  return scenes;
}
}  // namespace

const std::vector<std::string>& builtin_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, text] : builtins()) n.push_back(name);
    return n;
  }();
  return names;
}

Scene builtin_scene(const std::string& name) {
  auto it = builtins().find(name);
  if (it == builtins().end()) throw InputError("no built-in scene named " + name);
  return parse_scene(it->second, "built-in scene " + name);
}

}  // namespace morgana::scene
