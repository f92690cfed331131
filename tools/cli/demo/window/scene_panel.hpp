#pragma once
// The demo's Dear ImGui panel: a widget for every key of the scene table (scene_schema.hpp), generated from the
// table's types, ranges and choices, so no widget can produce a value the table does not allow; the per-pass GPU
// times; the last error; and the capture buttons. It only draws and reports: the demo applies the edits.
#include <string>
#include <vector>

#include "morgana/engine/timing.hpp"
#include "morgana/scene/scene.hpp"
#include "scene_edit.hpp"

namespace morgana::demo {

struct PanelInput {
  const scene::Scene& scene;             // as the renderer has it
  const std::vector<PassTime>& timings;  // of the newest completed frame that has them (may be old or empty)
  const std::string& frame_time;         // "12.3 ms (81 fps)"
  const std::string& error;              // the last refused change or renderer error; empty: none
};

struct PanelActions {
  std::vector<SceneEdit> edits;  // in widget order
  bool screenshot = false;       // PNG of the tone-mapped frame
  bool exr = false;              // EXR of the frame's linear radiance
  bool hide = false;
};

// Between ImGui::NewFrame() and ImGui::Render().
PanelActions draw_scene_panel(const PanelInput& input);

}  // namespace morgana::demo
