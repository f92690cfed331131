// `morgana demo`: the scene in a GLFW window with a Dear ImGui panel of every scene key, and keys for time of day,
// sky, atmosphere, wind and tone mapping.
#include "commands.hpp"
#include "demo.hpp"
#include "common/quality_option.hpp"

void morgana::cli::add_demo_commands(CLI::App& root) {
  auto opts = std::make_shared<morgana::demo::Options>();
  CLI::App* cmd = root.add_subcommand("demo", "Show a scene in a window (needs a display; see `render` otherwise)");
  cmd->add_option("--scene", opts->scene, "built-in scene name or scene JSON file")->capture_default_str();
  cmd->add_option("--width", opts->width, "window width in pixels [16, 8192] (default: the scene's)");
  cmd->add_option("--height", opts->height, "window height in pixels [16, 8192] (default: the scene's)");
  morgana::cli::add_quality_option(cmd, opts->quality, "auto");
  cmd->add_option("--frames", opts->frames, "run this many frames, then exit (for tests)");
  cmd->add_option("--screenshot", opts->screenshot,
                  "write a PNG of the last frame (tone-mapped, without the panel), then exit (after --frames, default 1)");
  cmd->add_option("--exr", opts->exr, "write an EXR of the last frame's linear radiance, then exit (after --frames, default 1)");
  cmd->add_option("--window-screenshot", opts->window_screenshot,
                  "write a PNG of the last frame as the window shows it (panel included), then exit");
  cmd->add_flag("--hide-panel", opts->hide_panel, "start with the panel hidden (H shows it)");
  cmd->add_option("--set", opts->set,
                  "KEY=VALUE: change a scene key the way the panel's widgets do (repeatable; e.g. sky.turbidity=8)");
  cmd->add_option("--set-after", opts->set_after, "apply the --set changes before this frame (default 0)");
  cmd->add_flag("--resize-test", opts->resize_test, "resize the window a few times while running (swapchain recreation)");
  cmd->add_flag("--validation", opts->validation,
                "Khronos validation on; exit 1 on any warning or error (also MORGANA_VALIDATION=1)");
  cmd->callback([opts] { morgana::demo::run(*opts); });
}
