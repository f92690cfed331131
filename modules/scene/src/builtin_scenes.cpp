// The built-in scenes: modules/scene/scenes/*.json, embedded by the build, so they pass through the same parser and
// checks as users' files.
// Mirages are arcminutes tall: the mirage scenes use a telephoto field of view (1 px ≈ 0.1-0.3').
// The quality settings (wave field, grid, shading) are left to the `quality` preset (quality.hpp).
#include <map>

#include "morgana/engine/error.hpp"
#include "morgana/scene/scene.hpp"

namespace morgana::scene {

namespace {
const std::map<std::string, const char*>& builtins() {
  static const std::map<std::string, const char*> scenes = {
#include "builtin_scenes.inc"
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
