// Reading, overriding, resolving and hashing swarmrl configs (text format of
// idl/swarmrl.proto). Errors that end a command throw ConfigError with a
// message naming the file, line and field.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "idl/swarmrl.pb.h"

namespace swarmrl::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses a config in protobuf text format. `source_name` names it in errors.
pb::Config parse_config(const std::string& text, const std::string& source_name);

// Reads and parses FILE.
pb::Config load_config_file(const std::string& path);

// Applies one `dotted.path=value` override (CLI `--set`). Repeated fields take
// a comma-separated list that replaces the whole field: model.hidden_sizes=64,64.
void apply_override(pb::Config& config, const std::string& assignment);

// load_config_file, then every override in order.
pb::Config load_config(const std::string& path, const std::vector<std::string>& overrides);

// Fills every unset optional field with its schema default, recursively, and
// empty model.hidden_sizes with [256, 256], so the printed text is complete.
void resolve_defaults(pb::Config& config);

// Text format of the (resolved) config, as written into run directories.
std::string to_text(const pb::Config& config);

// 64-bit FNV-1a hash of the deterministic serialization of the resolved env
// and model sections (what makes fragments and weights compatible); every DDS
// message carries it so that actors of another config are dropped.
std::uint64_t config_hash(const pb::Config& config);

}  // namespace swarmrl::config
