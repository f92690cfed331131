#pragma once
// `morgana ocean stats|height`, one file per subcommand.
#include <CLI/CLI.hpp>

namespace morgana::cli {

void add_ocean_height_command(CLI::App& ocean);

}  // namespace morgana::cli
