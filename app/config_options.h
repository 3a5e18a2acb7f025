// The options every config-taking command has (--config FILE, repeatable
// --set field=value) and the one path from them to the config the command
// runs with: load, override, resolve defaults, validate every section once.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "app/config_validation.h"
#include "idl/swarmrl.pb.h"

namespace swarmrl::cli {

struct ConfigOptions {
  std::string config_path;             // empty: the paper defaults
  std::vector<std::string> overrides;  // --set values, in order
  MemoryRole memory_role = MemoryRole::kNone;  // what the command trains here (check_memory)
};
void add_config_options(CLI::App& app, ConfigOptions& options, bool required = true);

// Command-line flags that stand for config fields (train --iterations, ...),
// applied after --set and before defaults are resolved.
using ConfigAdjustment = std::function<void(pb::Config&)>;

// --config FILE (or the paper defaults), every --set in order, `adjust`,
// every default filled in, then validate_config() and check_memory() for the
// command's memory_role. The result is what the
// command and every process it starts run with; it is never re-resolved.
// Throws ConfigError / ScenarioError / std::invalid_argument naming the field.
pb::Config resolve_config(const ConfigOptions& options, const ConfigAdjustment& adjust = {});

}  // namespace swarmrl::cli
