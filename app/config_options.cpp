#include "app/config_options.h"

#include "app/config_validation.h"
#include "idl/config_io.h"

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

pb::Config resolve_config(const ConfigOptions& options, const ConfigAdjustment& adjust) {
  pb::Config config;
  if (!options.config_path.empty()) config = config::load_config_file(options.config_path);
  for (const auto& assignment : options.overrides) config::apply_override(config, assignment);
  if (adjust) adjust(config);
  config::resolve_defaults(config);
  validate_config(config);
  check_memory(config, options.memory_role);
  return config;
}

}  // namespace swarmrl::cli
