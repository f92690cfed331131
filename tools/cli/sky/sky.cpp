#include "sky/sky.hpp"

#include "commands.hpp"

void morgana::cli::add_sky_commands(CLI::App& root) {
  CLI::App* sky = root.add_subcommand("sky", "The Hosek-Wilkie sky model");
  sky->require_subcommand(1);
  add_sky_eval_command(*sky);
  add_sky_image_command(*sky);
  add_sky_lighting_command(*sky);
}
