#include <iostream>

#include "app/commands.h"
#include "app/version.h"

namespace swarmrl::cli {

Command add_version_command(CLI::App& parent) {
  Command command;
  command.app = parent.add_subcommand("version", "Print the version and the DDS vendors built in");
  command.run = [] {
    std::cout << version_text() << "\n";
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
