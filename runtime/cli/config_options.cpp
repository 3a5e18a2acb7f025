#include "command.h"

namespace swarmrl::cli {

void add_config_options(CLI::App& app, ConfigOptions& options, bool required) {
  auto* config = app.add_option("--config", options.config_path,
                                "Experiment config, protobuf text format (configs/*.pbtxt)");
  config->check(CLI::ExistingFile);
  if (required) config->required();
  app.add_option("--set", options.overrides,
                 "Override one config field, dotted path: --set env.num_uavs=3 (repeatable)")
      ->allow_extra_args(false);
}

}  // namespace swarmrl::cli
