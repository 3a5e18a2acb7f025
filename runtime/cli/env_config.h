// The resolved config and scenario of a command that takes --config/--set.
#pragma once

#include "command.h"
#include "scenario.h"
#include "swarmrl.pb.h"

namespace swarmrl::cli {

// --config FILE (or the paper defaults when no file is given), then every
// --set in order, resolved. Throws ConfigError / ScenarioError.
pb::Config load_resolved_config(const ConfigOptions& options);

}  // namespace swarmrl::cli
