#include "env_config.h"

#include "config_io.h"

namespace swarmrl::cli {

pb::Config load_resolved_config(const ConfigOptions& options) {
  pb::Config config;
  if (!options.config_path.empty()) {
    config = config::load_config(options.config_path, options.overrides);
  } else {
    for (const auto& assignment : options.overrides) config::apply_override(config, assignment);
  }
  config::resolve_defaults(config);
  return config;
}

}  // namespace swarmrl::cli
