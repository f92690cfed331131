#pragma once
// One subcommand of a `morgana` command group: its options live as long as the command.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace morgana::cli {

// Adds `name` to `group`: `declare` binds its flags to an Options that lives as long as the command, `run` runs
// on the parsed values.
template <typename Options>
void add_command(CLI::App& group, const std::string& name, const std::string& description,
                 void (*declare)(CLI::App&, Options&), void (*run)(const Options&)) {
  auto options = std::make_shared<Options>();
  CLI::App* command = group.add_subcommand(name, description);
  declare(*command, *options);
  command->callback([options, run] { run(*options); });
}

}  // namespace morgana::cli
