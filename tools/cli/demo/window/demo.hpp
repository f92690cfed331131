#pragma once
// `morgana demo`: the scene in a window with a Dear ImGui panel and keys; the reference host of
// docs/integration.md (frames in flight, swapchain, teardown).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace morgana::demo {

struct Options {
  std::string scene = "default";  // built-in name or JSON file
  uint32_t width = 0, height = 0; // window size; 0: the scene's resolution
  std::optional<std::string> quality;  // beats the scene's `quality` (absent from both: auto)
  uint32_t frames = 0;            // run this many frames, then exit; 0: until Esc or the window closes
  std::string screenshot;         // write a PNG of the last frame (tone-mapped, without the panel), then exit
  std::string exr;                // write an EXR of the last frame's linear radiance, then exit
  std::string window_screenshot;  // write a PNG of the last frame as the window shows it (panel included), then exit
  bool resize_test = false;       // resize the window a few times while running
  bool validation = false;        // also MORGANA_VALIDATION=1: fail on any validation message
  bool hide_panel = false;        // start with the panel hidden (H shows it)
  std::vector<std::string> set;   // KEY=VALUE edits applied as the panel's widgets apply theirs...
  uint32_t set_after = 0;         // ...before frame `set_after` is recorded
};

// Throws morgana::InputError for bad options or scenes, morgana::Error for everything else (no display
// included, and validation messages when validating).
void run(const Options& options);

}  // namespace morgana::demo
