#pragma once
// `morgana sky eval|image|lighting`: the CPU sky model and the GPU sky texture, one file per subcommand.
#include <CLI/CLI.hpp>

namespace morgana::cli {

void add_sky_eval_command(CLI::App& sky);
void add_sky_image_command(CLI::App& sky);
void add_sky_lighting_command(CLI::App& sky);

}  // namespace morgana::cli
