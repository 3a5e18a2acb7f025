// A `swarmrl` subcommand: the CLI11 app it parsed into and the function that
// runs it. Each subcommand lives in its own file and adds itself with an
// add_*_command() function listed in commands.h.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace swarmrl::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // exit code of the command
};

// Adds the options every config-taking command has: --config FILE and
// repeatable --set field=value.
struct ConfigOptions {
  std::string config_path;
  std::vector<std::string> overrides;
};
void add_config_options(CLI::App& app, ConfigOptions& options, bool required = true);

}  // namespace swarmrl::cli
