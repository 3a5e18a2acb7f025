// A `swarmrl` subcommand: the CLI11 app it parsed into and the function that
// runs it. Each subcommand lives in its own file and adds itself with an
// add_*_command() function listed in commands.h.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace swarmrl::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // exit code of the command
};

// A subcommand of `parent` whose run() the caller sets.
inline Command make_command(CLI::App& parent, const std::string& name, const std::string& description) {
  return {parent.add_subcommand(name, description), {}};
}

// An option whose value must lie in [min, max], its default shown in --help.
template <class T>
CLI::Option* add_ranged_option(CLI::App& app, const std::string& name, T& value,
                               const std::string& description, std::type_identity_t<T> min,
                               std::type_identity_t<T> max) {
  return app.add_option(name, value, description)
      ->check(CLI::Range(min, max))
      ->capture_default_str();
}

}  // namespace swarmrl::cli
