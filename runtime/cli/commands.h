// Every subcommand of `swarmrl`, one file each.
#pragma once

#include "command.h"

namespace swarmrl::cli {

Command add_version_command(CLI::App& parent);
Command add_learner_command(CLI::App& parent);
Command add_actor_command(CLI::App& parent);
Command add_monitor_command(CLI::App& parent);
Command add_train_command(CLI::App& parent);

}  // namespace swarmrl::cli
