#include "sky/sky.hpp"

#include "commands.hpp"
#include "common/command.hpp"

void morgana::cli::add_sky_commands(CLI::App& root) {
  CLI::App& sky = add_group(root, "sky", "The Hosek-Wilkie sky model");
  add_sky_eval_command(sky);
  add_sky_image_command(sky);
  add_sky_lighting_command(sky);
}
