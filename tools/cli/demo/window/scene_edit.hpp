#pragma once
// One change to one scene key, as the panel's widgets and `--set KEY=VALUE` make it: both go through apply_edit,
// which checks the value against the scene table (scene_schema.hpp) before it writes it.
#include <string>
#include <variant>
#include <vector>

#include "morgana/scene/scene.hpp"

namespace morgana::demo {

struct SceneEdit {
  std::string key;  // a scene table key, "sky.turbidity"
  // numbers and integers: double; flags: bool; strings (an empty one unsets sun.date_utc): string; lists: vector.
  std::variant<double, bool, std::string, std::vector<double>> value;
};

// Writes the edit into `scene`; InputError "KEY: ..." for an unknown key, a value of the wrong type or outside the
// table's range (the scene is then unchanged).
void apply_edit(scene::Scene& scene, const SceneEdit& edit);

// "sky.turbidity=8", "ocean.enabled=false", "atmosphere.bands_nm=450,550,650" (empty: the default bands);
// InputError naming the text for a malformed one.
SceneEdit parse_edit(const std::string& text);

// "sky.turbidity = 8", for the console and the panel.
std::string describe(const SceneEdit& edit);

}  // namespace morgana::demo
