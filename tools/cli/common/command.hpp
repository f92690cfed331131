#pragma once
// The `morgana` command groups and their subcommands.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace morgana::cli {

// A command group of `root` (`morgana <name> <subcommand>`): one of its subcommands must be given.
inline CLI::App& add_group(CLI::App& root, const std::string& name, const std::string& description) {
  CLI::App& group = *root.add_subcommand(name, description);
  group.require_subcommand(1);
  return group;
}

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
