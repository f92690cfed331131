#pragma once
// What the demo's keys do to the scene. Plain functions over the Scene so they are testable without a window.
#include <string>

#include "morgana/scene/scene.hpp"

namespace morgana::demo {

enum class Key { sun_up, sun_down, turbidity, profile, wind, tonemapper, exposure, auto_exposure, screenshot, panel, quit };

struct KeyPress {
  Key key;
  bool shift = false;
};

// Changes the scene for one key press and returns what changed, for the console ("turbidity 3.5"). A step that
// would leave a parameter's range stops at the limit and says so. Screenshot, panel and quit leave the scene alone.
std::string apply(const KeyPress& press, scene::Scene& scene);

// The key list printed on start.
const char* key_help();

}  // namespace morgana::demo
